// Internal helpers of the trackers' windows: the resampled window and our CIE Lab conversion,
// against OpenCV.
#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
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

// The definition, in double: sRGB gamma, D65, CIE's f(t); the planes' scaling.
cv::Vec3d reference_lab_planes(const cv::Vec3b& bgr) {
  auto linear = [](int v) {
    const double c = v / 255.0;
    return c <= 0.04045 ? c / 12.92 : std::pow((c + 0.055) / 1.055, 2.4);
  };
  auto f = [](double t) { return t > 0.008856 ? std::cbrt(t) : 7.787 * t + 16.0 / 116.0; };
  const double b = linear(bgr[0]), g = linear(bgr[1]), r = linear(bgr[2]);
  const double X = (0.412453 * r + 0.357580 * g + 0.180423 * b) / 0.950456;
  const double Y = 0.212671 * r + 0.715160 * g + 0.072169 * b;
  const double Z = (0.019334 * r + 0.119193 * g + 0.950227 * b) / 1.088754;
  const double L = Y > 0.008856 ? 116.0 * f(Y) - 16.0 : 903.3 * Y;
  return {L / 100.0 - 0.5, (500.0 * (f(X) - f(Y)) + 128.0) / 255.0 - 0.5, (200.0 * (f(Y) - f(Z)) + 128.0) / 255.0 - 0.5};
}

// The turned window at a turn near 0 is the upright window: the same pixels where that one copies
// the frame's, and within half a grey level on average where it interpolates (OpenCV's bilinear
// weights are fixed point). Before, the turned window was resampled from a window rounded up to a pixel more: a
// turn of 1e-7 rad blurred it by about a pixel (a mean difference of 1.2 grey levels on a copy).
TEST(ImageWindow, ATurnNearZeroGivesTheUprightWindow) {
  cv::Mat frame(360, 480, CV_8UC1);
  cv::randu(frame, 0, 256);
  struct Case {
    cv::Size2d size;
    cv::Size out;
    double max_mean_difference;
  };
  for (const Case& c : {Case{{64.0, 64.0}, {64, 64}, 0.0},       // a copy
                        Case{{30.0, 80.0}, {64, 160}, 0.5},      // enlarged
                        Case{{200.0, 190.0}, {128, 120}, 0.5}})  // shrunk by less than 2
  {
    SCOPED_TRACE(c.size.width);
    const detail::ImageWindow upright = detail::sample_window(frame, {200.5, 150.5}, c.size, c.out);
    for (const double angle : {1e-7, -1e-7}) {
      // At the upright window's own (whole-pixel) centre and size.
      const detail::ImageWindow turned = detail::sample_window(frame, upright.centre, upright.size, c.out, angle);
      ASSERT_EQ(turned.pixels.size(), upright.pixels.size());
      // Inside: at the edge the upright window's resize replicates its own border where the turned
      // one reads the frame's next pixel.
      const cv::Rect inside{1, 1, c.out.width - 2, c.out.height - 2};
      cv::Mat difference;
      cv::absdiff(turned.pixels(inside), upright.pixels(inside), difference);
      EXPECT_LE(cv::mean(difference)[0], c.max_mean_difference) << angle;
    }
  }
}

TEST(ImageWindow, LabPlanesEqualTheDefinitionToFloatPrecision) {
  cv::Mat bgr(32, 32, CV_8UC3);
  cv::RNG rng(3);
  rng.fill(bgr, cv::RNG::UNIFORM, 0, 256);
  bgr.at<cv::Vec3b>(0, 0) = {255, 255, 255};  // the top of the cube root's range
  bgr.at<cv::Vec3b>(0, 1) = {0, 0, 25};       // just above f(t)'s linear part
  std::vector<cv::Mat> planes;
  detail::append_lab_planes(bgr, planes);
  double worst = 0.0;
  for (int y = 0; y < bgr.rows; ++y) {
    for (int x = 0; x < bgr.cols; ++x) {
      const cv::Vec3d expected = reference_lab_planes(bgr.at<cv::Vec3b>(y, x));
      for (int c = 0; c < 3; ++c) worst = std::max(worst, std::abs(planes[std::size_t(c)].at<float>(y, x) - expected[c]));
    }
  }
  EXPECT_LT(worst, 2e-5);  // a few float roundings of values about 1; a cube root off by 1e-3 gives 0.1
}

// Bilinear interpolation by its definition, in double, the border replicated.
double reference_bilinear(const cv::Mat& src, double x, double y, int c) {
  const auto at = [&](int yy, int xx) {
    return double(src.ptr<std::uint8_t>(std::clamp(yy, 0, src.rows - 1))[std::clamp(xx, 0, src.cols - 1) * src.channels() + c]);
  };
  const int x0 = int(std::floor(x)), y0 = int(std::floor(y));
  const double ax = x - x0, ay = y - y0;
  return (1 - ay) * ((1 - ax) * at(y0, x0) + ax * at(y0, x0 + 1)) + ay * ((1 - ax) * at(y0 + 1, x0) + ax * at(y0 + 1, x0 + 1));
}

TEST(ImageWindow, ScaledResamplingIsBilinearAndFollowsWarpAffinesConvention) {
  cv::RNG rng(5);
  for (const int type : {CV_8UC1, CV_8UC3}) {
    cv::Mat src(37, 41, type);
    rng.fill(src, cv::RNG::UNIFORM, 0, 256);
    cv::GaussianBlur(src, src, {5, 5}, 1.5);  // gradients a warp's 1/32 px position steps move by little
    struct Case { cv::Point2d origin, step; cv::Size out; };
    // Shrinking, enlarging, unequal axes, and reaching past every edge.
    for (const Case& k : {Case{{3.3, 2.7}, {1.37, 1.21}, {24, 20}}, Case{{10.25, 8.6}, {0.43, 0.51}, {33, 29}},
                          Case{{-4.6, -3.2}, {1.9, 1.6}, {28, 28}}}) {
      cv::Mat ours, opencv;
      detail::resample_scaled(src, k.origin, k.step, k.out, ours);
      const cv::Matx23d map{k.step.x, 0.0, k.origin.x, 0.0, k.step.y, k.origin.y};
      cv::warpAffine(src, opencv, map, k.out, cv::INTER_LINEAR | cv::WARP_INVERSE_MAP, cv::BORDER_REPLICATE);
      ASSERT_EQ(ours.size(), k.out);
      ASSERT_EQ(ours.type(), type);
      double worst_exact = 0.0, worst_opencv = 0.0;
      for (int v = 0; v < k.out.height; ++v) {
        for (int u = 0; u < k.out.width; ++u) {
          for (int c = 0; c < src.channels(); ++c) {
            const double got = ours.ptr<std::uint8_t>(v)[u * src.channels() + c];
            const double exact = reference_bilinear(src, k.origin.x + k.step.x * u, k.origin.y + k.step.y * v, c);
            worst_exact = std::max(worst_exact, std::abs(got - exact));
            worst_opencv = std::max(worst_opencv, std::abs(got - opencv.ptr<std::uint8_t>(v)[u * src.channels() + c]));
          }
        }
      }
      EXPECT_LE(worst_exact, 0.5 + 1e-3) << "only the final rounding";
      EXPECT_LE(worst_opencv, 2.0) << "the same pixel-centre convention as warpAffine";
    }
  }
}

TEST(ImageWindow, CellMeansEqualOpenCvsAreaResizeByAWholeFactor) {
  cv::RNG rng(9);
  for (const int type : {CV_8UC1, CV_8UC3}) {
    for (const int cell : {2, 3, 4, 5, 8}) {
      cv::Mat image(cell * 7, cell * 9, type);
      rng.fill(image, cv::RNG::UNIFORM, 0, 256);
      cv::Mat ours, expected;
      detail::cell_means(image, cell, ours);
      cv::resize(image, expected, {9, 7}, 0, 0, cv::INTER_AREA);
      ASSERT_EQ(ours.size(), expected.size());
      ASSERT_EQ(ours.type(), type);
      // Equal; OpenCV's fast path for a factor of 2 rounds halves up where the general one (and
      // ours) rounds them to even.
      EXPECT_LE(cv::norm(ours, expected, cv::NORM_INF), cell == 2 ? 1.0 : 0.0) << "cell " << cell << ", type " << type;
    }
  }
  cv::Mat out;
  EXPECT_THROW(detail::cell_means(cv::Mat(10, 9, CV_8U), 4, out), cv::Exception);  // not whole cells
}

}  // namespace
}  // namespace superion::vision
