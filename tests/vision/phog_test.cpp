#include "superion/vision/phog.h"

#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>

#include <cmath>
#include <numeric>

#include "synthetic_scene.h"

namespace superion::vision {
namespace {

// A 32x32 patch: dark (50) left of column `edge_x`, bright (200) from it on; `flip` swaps them.
cv::Mat vertical_step(int edge_x, bool flip = false) {
  cv::Mat patch(32, 32, CV_8UC1, cv::Scalar(flip ? 200 : 50));
  patch.colRange(edge_x, 32).setTo(flip ? 50 : 200);
  return patch;
}

PhogConfig config(int bins, double range, int levels) {
  PhogConfig c;
  c.bins = bins;
  c.angle_range_deg = range;
  c.levels = levels;
  return c;
}

float sum(const std::vector<float>& v, std::size_t from, std::size_t count) {
  return std::accumulate(v.begin() + long(from), v.begin() + long(from + count), 0.0f);
}

TEST(Phog, LengthIsBinsTimesPyramidCells) {
  EXPECT_EQ(phog_length(config(60, 360, 2)), 60u * 21u);
  EXPECT_EQ(phog_length(config(8, 180, 0)), 8u);
  EXPECT_EQ(phog_length(config(4, 360, 3)), 4u * 85u);
}

TEST(Phog, DarkToBrightVerticalEdgePointsAtZeroDegrees) {
  // Gradient along +x everywhere on the edge: all mass in bin 0 at level 0.
  const Result<Phog> p = compute_phog(vertical_step(16), config(4, 360, 0));
  ASSERT_TRUE(p.is_ok()) << p.error();
  ASSERT_EQ(p.value().histogram.size(), 4u);
  EXPECT_GT(p.value().edge_pixels, 0);
  EXPECT_FLOAT_EQ(p.value().histogram[0], 1.0f);
  EXPECT_FLOAT_EQ(p.value().histogram[1] + p.value().histogram[2] + p.value().histogram[3], 0.0f);
}

TEST(Phog, BrightToDarkEdgeIs180DegreesSignedAndZeroUnsigned) {
  const Result<Phog> signed_phog = compute_phog(vertical_step(16, true), config(4, 360, 0));
  ASSERT_TRUE(signed_phog.is_ok());
  EXPECT_FLOAT_EQ(signed_phog.value().histogram[2], 1.0f);  // 180 / 90 = bin 2
  const Result<Phog> unsigned_phog = compute_phog(vertical_step(16, true), config(4, 180, 0));
  ASSERT_TRUE(unsigned_phog.is_ok());
  EXPECT_FLOAT_EQ(unsigned_phog.value().histogram[0], 1.0f);  // 180 is 0 when unsigned
}

TEST(Phog, HorizontalEdgePointsDownTheImage) {
  cv::Mat patch(32, 32, CV_8UC1, cv::Scalar(50));
  patch.rowRange(16, 32).setTo(200);  // gradient +y: 90 degrees with y down
  const Result<Phog> p = compute_phog(patch, config(4, 360, 0));
  ASSERT_TRUE(p.is_ok());
  EXPECT_FLOAT_EQ(p.value().histogram[1], 1.0f);
}

TEST(Phog, PyramidCellsHoldTheEdgeWhereItIs) {
  // Edge in the left half: at level 1 only the left cells (0: top-left, 2: bottom-left) vote, and
  // each level carries half of the unit mass (two levels).
  const Result<Phog> p = compute_phog(vertical_step(8), config(4, 360, 1));
  ASSERT_TRUE(p.is_ok());
  const std::vector<float>& h = p.value().histogram;
  ASSERT_EQ(h.size(), 20u);
  EXPECT_NEAR(sum(h, 0, 4), 0.5f, 1e-6);
  EXPECT_NEAR(sum(h, 4, 4) + sum(h, 12, 4), 0.5f, 1e-6);  // level 1, cells 0 and 2
  EXPECT_FLOAT_EQ(sum(h, 8, 4) + sum(h, 16, 4), 0.0f);    // cells 1 and 3 (right half)
  EXPECT_NEAR(sum(h, 4, 4), sum(h, 12, 4), 1e-6);          // top and bottom alike
}

TEST(Phog, FlatPatchHasNoEdgesAndAZeroHistogram) {
  const Result<Phog> p = compute_phog(cv::Mat(20, 20, CV_8UC1, cv::Scalar(90)), PhogConfig{});
  ASSERT_TRUE(p.is_ok());
  EXPECT_EQ(p.value().edge_pixels, 0);
  EXPECT_FLOAT_EQ(sum(p.value().histogram, 0, p.value().histogram.size()), 0.0f);
}

TEST(Phog, BinIndexWrapsAtExactlyTheRange) {
  EXPECT_EQ(orientation_bin(360.0, config(60, 360, 0)), 0);
  EXPECT_EQ(orientation_bin(359.999, config(60, 360, 0)), 59);
  EXPECT_EQ(orientation_bin(180.0, config(9, 180, 0)), 0);
  EXPECT_EQ(orientation_bin(179.9, config(9, 180, 0)), 8);
  EXPECT_EQ(orientation_bin(0.0, config(9, 180, 0)), 0);
  EXPECT_EQ(orientation_bin(45.0, config(8, 360, 0)), 1);
}

TEST(Phog, ChiSquareHandComputed) {
  EXPECT_DOUBLE_EQ(chi_square_distance({0.5f, 0.5f}, {0.5f, 0.5f}), 0.0);
  EXPECT_DOUBLE_EQ(chi_square_distance({1.0f, 0.0f}, {0.0f, 1.0f}), 2.0);
  // (0.5-1)^2/1.5 + (0.5-0)^2/0.5 = 1/6 + 1/2
  EXPECT_NEAR(chi_square_distance({0.5f, 0.5f}, {1.0f, 0.0f}), 2.0 / 3.0, 1e-7);
  EXPECT_DOUBLE_EQ(chi_square_distance({0.0f, 0.0f}, {0.0f, 0.0f}), 0.0);  // empty bins skipped
  EXPECT_TRUE(std::isinf(chi_square_distance({1.0f}, {0.5f, 0.5f})));
}

TEST(Phog, RoiOfAFrameIsClippedAndTooSmallRoisAreRefused) {
  cv::Mat frame(40, 40, CV_16UC1, cv::Scalar(50 * 256));
  frame.colRange(20, 40).setTo(200 * 256);
  const Result<Phog> partly_outside = compute_phog(frame, {10, -10, 20, 30}, config(4, 360, 0));
  ASSERT_TRUE(partly_outside.is_ok()) << partly_outside.error();
  EXPECT_FLOAT_EQ(partly_outside.value().histogram[0], 1.0f);
  EXPECT_FALSE(compute_phog(frame, {100, 100, 10, 10}, PhogConfig{}).is_ok());
  EXPECT_FALSE(compute_phog(frame, {0, 0, 3, 3}, PhogConfig{}).is_ok());
  EXPECT_FALSE(compute_phog(cv::Mat{}, {0, 0, 10, 10}, PhogConfig{}).is_ok());
}

TEST(Phog, LargeRoiIsShrunkFirstWithTheSameShape) {
  cv::Mat big(400, 400, CV_8UC1, cv::Scalar(50));
  big.colRange(100, 400).setTo(200);
  PhogConfig c = config(8, 360, 2);
  c.max_side_px = 64;
  const Result<Phog> shrunk = compute_phog(big, c);
  ASSERT_TRUE(shrunk.is_ok());
  EXPECT_LT(shrunk.value().edge_pixels, 200);  // about 64 rows of edge, not 400
  EXPECT_GT(shrunk.value().histogram[0], 0.3f);
}

TEST(Phog, TheRoiOfAGreyOrAColourFrameSeesNothingAroundIt) {
  // A flat ROI inside a frame whose edges run along the ROI's border: the same zero PHOG whether
  // the frame is grey (the ROI a view into it) or colour (the ROI converted into a copy); the
  // gradient filters must not reach past the ROI.
  cv::Mat gray(60, 60, CV_8UC1, cv::Scalar(30));
  gray(cv::Rect{20, 20, 20, 20}).setTo(200);
  cv::Mat bgr;
  cv::cvtColor(gray, bgr, cv::COLOR_GRAY2BGR);
  for (const cv::Mat& frame : {gray, bgr}) {
    const Result<Phog> p = compute_phog(frame, {20, 20, 20, 20}, config(4, 360, 1));
    ASSERT_TRUE(p.is_ok()) << p.error();
    EXPECT_EQ(p.value().edge_pixels, 0) << "channels " << frame.channels();
  }
  // And a ROI shrunk first (longer side above max_side_px) likewise.
  PhogConfig c = config(4, 360, 1);
  c.max_side_px = 10;
  for (const cv::Mat& frame : {gray, bgr}) {
    const Result<Phog> p = compute_phog(frame, {20, 20, 20, 20}, c);
    ASSERT_TRUE(p.is_ok()) << p.error();
    EXPECT_EQ(p.value().edge_pixels, 0) << "shrunk, channels " << frame.channels();
  }
}

// The same texture at its contrast (grey-level std 40) and at a quarter of it, as through turbid
// water: with thresholds that follow the contrast the dim view keeps nearly all its edges and its
// PHOG (measured: 92 % of the edges, distance 0.010); with fixed thresholds it keeps about a third
// and its PHOG moves away (0.155).
TEST(Phog, ADimViewKeepsItsEdgesWhenTheThresholdsFollowTheContrast) {
  cv::Mat noise(96, 96, CV_32F);
  cv::RNG rng(61);
  rng.fill(noise, cv::RNG::NORMAL, 0.0, 1.0);
  cv::GaussianBlur(noise, noise, {0, 0}, 3.0);
  cv::Scalar mean, stddev;
  cv::meanStdDev(noise, mean, stddev);
  cv::Mat patch, dim;
  noise.convertTo(patch, CV_8U, 40.0 / stddev[0], 128.0);
  cv::meanStdDev(patch, mean, stddev);
  ASSERT_GT(stddev[0], PhogConfig{}.contrast_reference);  // the full view keeps the fixed thresholds
  patch.convertTo(dim, CV_8U, 0.25, 96.0);

  const Result<Phog> full = compute_phog(patch, PhogConfig{}), adapted = compute_phog(dim, PhogConfig{});
  PhogConfig fixed_thresholds;
  fixed_thresholds.contrast_reference = 0.0;
  const Result<Phog> fixed = compute_phog(dim, fixed_thresholds);
  ASSERT_TRUE(full.is_ok() && adapted.is_ok() && fixed.is_ok());
  ASSERT_GT(full.value().edge_pixels, 1000);
  EXPECT_GT(adapted.value().edge_pixels, 0.85 * full.value().edge_pixels);
  EXPECT_LT(chi_square_distance(adapted.value().histogram, full.value().histogram), 0.03);
  EXPECT_LT(fixed.value().edge_pixels, 0.5 * full.value().edge_pixels);
  EXPECT_GT(chi_square_distance(fixed.value().histogram, full.value().histogram), 0.1);
}

TEST(Phog, ValidateNamesTheKey) {
  PhogConfig c;
  c.bins = 0;
  try {
    c.validate();
    FAIL() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("phog.bins"), std::string::npos) << e.what();
  }
  c = PhogConfig{};
  c.angle_range_deg = 90;
  EXPECT_THROW(c.validate(), std::invalid_argument);
  c = PhogConfig{};
  c.canny_high = c.canny_low / 2;
  EXPECT_THROW(c.validate(), std::invalid_argument);
  for (const double bad : {-1.0, 200.0, std::nan("")}) {
    c = PhogConfig{};
    c.contrast_reference = bad;
    EXPECT_THROW(c.validate(), std::invalid_argument) << bad;
  }
  c = PhogConfig{};
  c.min_threshold_scale = 0.0;
  try {
    c.validate();
    ADD_FAILURE() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("phog.min_threshold_scale"), std::string::npos) << e.what();
  }
  EXPECT_NO_THROW(PhogConfig{}.validate());
}

}  // namespace
}  // namespace superion::vision
