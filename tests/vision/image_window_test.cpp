// Internal helpers of the trackers' windows: the resampled window and our CIE Lab conversion,
// against OpenCV.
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

// What sample_window's area averaging must equal: the window built with a replicated border, then
// OpenCV's INTER_AREA.
cv::Mat reference_window(const cv::Mat& frame, int x0, int y0, int width, int height, const cv::Size& out_size) {
  const cv::Rect wanted{x0, y0, width, height};
  const cv::Rect inside = wanted & cv::Rect{0, 0, frame.cols, frame.rows};
  cv::Mat crop, out;
  cv::copyMakeBorder(frame(inside), crop, inside.y - y0, (y0 + height) - (inside.y + inside.height), inside.x - x0,
                     (x0 + width) - (inside.x + inside.width), cv::BORDER_REPLICATE);
  cv::resize(crop, out, out_size, 0, 0, cv::INTER_AREA);
  return out;
}

TEST(ImageWindow, AreaAveragingEqualsOpenCvsOnTheBorderedWindowInsideAndAcrossTheFrameEdge) {
  cv::RNG rng(11);
  for (const int type : {CV_8UC1, CV_8UC3}) {
    cv::Mat frame(120, 160, type);
    rng.fill(frame, cv::RNG::UNIFORM, 0, 256);
    // Whole multiples (OpenCV's fast path) and fractional ratios; inside, across one edge, across
    // two, and larger than the frame.
    struct Case { cv::Point2d centre; cv::Size2d size; cv::Size out; };
    const std::vector<Case> cases = {
        {{80, 60}, {64, 48}, {32, 24}},    {{80, 60}, {66, 49}, {20, 14}},  {{10, 60}, {90, 40}, {30, 13}},
        {{150, 5}, {70, 75}, {21, 17}},    {{80, 60}, {326, 482}, {108, 160}}, {{0, 119}, {41, 41}, {10, 10}},
        {{159.4, 0.6}, {100, 31}, {25, 7}},
    };
    for (const Case& c : cases) {
      const detail::ImageWindow w = detail::sample_window(frame, c.centre, c.size, c.out);
      const int x0 = int(std::lround(w.centre.x - 0.5 * (w.size.width - 1)));
      const int y0 = int(std::lround(w.centre.y - 0.5 * (w.size.height - 1)));
      const cv::Mat expected = reference_window(frame, x0, y0, int(w.size.width), int(w.size.height), c.out);
      ASSERT_EQ(w.pixels.size(), c.out);
      ASSERT_EQ(w.pixels.type(), type);
      cv::Mat diff;
      cv::absdiff(w.pixels, expected, diff);
      double worst = 0.0;
      cv::minMaxLoc(diff.reshape(1), nullptr, &worst);
      // The same weights; only the order of the float sums and the rounding differ.
      EXPECT_LE(worst, 1.0) << "window " << c.size << " at " << c.centre << " to " << c.out << ", type " << type;
    }
  }
}

TEST(ImageWindow, AConstantFrameGivesTheSameConstantWindowWhereverItIs) {
  const cv::Mat frame(48, 64, CV_8UC3, cv::Scalar(10, 128, 250));
  for (const cv::Point2d centre : {cv::Point2d{32, 24}, cv::Point2d{-5, 60}, cv::Point2d{63, 0}}) {
    const detail::ImageWindow w = detail::sample_window(frame, centre, {90, 70}, {30, 20});
    cv::Mat diff;
    cv::absdiff(w.pixels, cv::Scalar(10, 128, 250), diff);
    double worst = 0.0;
    cv::minMaxLoc(diff.reshape(1), nullptr, &worst);
    EXPECT_EQ(worst, 0.0) << centre;
  }
}

}  // namespace
}  // namespace superion::vision
