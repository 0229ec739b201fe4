// fHOG (Felzenszwalb et al. 2010): size, range, orientation of an edge, and invariance to contrast.
#include "superion/vision/fhog.h"

#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>

#include "synthetic_scene.h"

namespace superion::vision {
namespace {

double plane_sum(const std::vector<cv::Mat>& planes, int channel) { return cv::sum(planes[std::size_t(channel)])[0]; }

TEST(Fhog, HasThirtyOneBoundedPlanesOfWholeCells) {
  cv::Mat gray;
  cv::cvtColor(testing::textured_image({67, 50}, 5), gray, cv::COLOR_BGR2GRAY);
  std::vector<cv::Mat> planes;
  compute_fhog(gray, 4, planes);
  ASSERT_EQ(planes.size(), std::size_t(kFhogChannels));
  for (const cv::Mat& p : planes) {
    EXPECT_EQ(p.size(), (cv::Size{16, 12}));
    double lo = 0, hi = 0;
    cv::minMaxLoc(p, &lo, &hi);
    EXPECT_GE(lo, 0.0);
    EXPECT_LE(hi, 4 * 0.2 * 0.5 * 2 + 1e-6);  // a sum of four truncated values
  }
}

TEST(Fhog, AVerticalEdgeVotesForTheHorizontalGradient) {
  cv::Mat image(32, 32, CV_8U, cv::Scalar(40));
  image.colRange(16, 32).setTo(200);  // dark to bright along +x: gradient at 0 degrees
  std::vector<cv::Mat> planes;
  compute_fhog(image, 4, planes);
  // Contrast-sensitive bin 0 (0 deg, with its neighbour 17 by linear voting) dominates bin 9 (180 deg).
  EXPECT_GT(plane_sum(planes, 0) + plane_sum(planes, 17), 5.0 * (plane_sum(planes, 9) + plane_sum(planes, 8) + 1e-3));
  // A flat image has no gradient: all zero.
  compute_fhog(cv::Mat(32, 32, CV_8U, cv::Scalar(90)), 4, planes);
  for (int c = 0; c < kFhogChannels; ++c) EXPECT_EQ(plane_sum(planes, c), 0.0);
}

TEST(Fhog, NormalisationMakesItContrastInvariant) {
  cv::Mat gray, darker;
  cv::cvtColor(testing::textured_image({48, 48}, 6), gray, cv::COLOR_BGR2GRAY);
  gray.convertTo(darker, CV_32F, 0.5);  // float: no 8-bit rounding of the halved gradients
  std::vector<cv::Mat> a, b;
  compute_fhog(gray, 4, a);
  compute_fhog(darker, 4, b);
  double diff = 0.0, total = 0.0;
  for (int c = 0; c < kFhogChannels; ++c) {
    diff += cv::norm(a[std::size_t(c)], b[std::size_t(c)], cv::NORM_L1);
    total += cv::norm(a[std::size_t(c)], cv::NORM_L1);
  }
  EXPECT_LT(diff / total, 0.05);
}

TEST(Fhog, RefusesAnImageSmallerThanACell) {
  std::vector<cv::Mat> planes;
  EXPECT_THROW(compute_fhog(cv::Mat(3, 3, CV_8U, cv::Scalar(1)), 4, planes), cv::Exception);
  EXPECT_THROW(compute_fhog(cv::Mat(8, 8, CV_8UC3), 4, planes), cv::Exception);
}

}  // namespace
}  // namespace superion::vision
