// Internal helpers of the trackers' windows: our CIE Lab conversion against OpenCV's.
#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>

#include <vector>

#include "image_window.h"

namespace superion::vision {
namespace {

TEST(ImageWindow, LabPlanesMatchOpenCvsEightBitLab) {
  cv::Mat bgr(16, 16, CV_8UC3);
  cv::RNG rng(7);
  rng.fill(bgr, cv::RNG::UNIFORM, 0, 256);
  bgr.at<cv::Vec3b>(0, 0) = {0, 0, 0};
  bgr.at<cv::Vec3b>(0, 1) = {255, 255, 255};
  bgr.at<cv::Vec3b>(0, 2) = {3, 2, 1};  // the linear part of f(t)
  cv::Mat reference;
  cv::cvtColor(bgr, reference, cv::COLOR_BGR2Lab);
  std::vector<cv::Mat> planes(2);  // appended after what is there
  detail::append_lab_planes(bgr, planes);
  ASSERT_EQ(planes.size(), 5u);
  double worst = 0.0;
  for (int y = 0; y < bgr.rows; ++y) {
    for (int x = 0; x < bgr.cols; ++x) {
      for (int c = 0; c < 3; ++c) {
        const double ours = (planes[2 + std::size_t(c)].at<float>(y, x) + 0.5) * 255.0;
        worst = std::max(worst, std::abs(ours - reference.at<cv::Vec3b>(y, x)[c]));
      }
    }
  }
  // OpenCV's 8-bit path interpolates lookup tables and rounds to whole units.
  EXPECT_LT(worst, 1.5);
}

}  // namespace
}  // namespace superion::vision
