// fHOG (Felzenszwalb et al. 2010): size, range, orientation of an edge, and invariance to contrast.
#include "superion/vision/fhog.h"

#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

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

// fHOG by its definition, one pixel and one cell at a time in double: centred differences with
// the border replicated, votes bilinear in space (cell centres at (c + 0.5) cell) and linear in
// orientation, the four 2x2-block normalisations (edge cells standing in for missing neighbours),
// truncation at 0.2, and the sums over the normalisations.
std::vector<cv::Mat> reference_fhog(const cv::Mat& gray, int cell) {
  const int cx = gray.cols / cell, cy = gray.rows / cell;
  std::vector<double> hist(std::size_t(cx * cy * 18), 0.0);
  auto at = [&](int y, int x) {
    return double(gray.at<std::uint8_t>(std::clamp(y, 0, gray.rows - 1), std::clamp(x, 0, gray.cols - 1)));
  };
  for (int y = 0; y < cy * cell; ++y) {
    for (int x = 0; x < cx * cell; ++x) {
      const double gx = at(y, x + 1) - at(y, x - 1), gy = at(y + 1, x) - at(y - 1, x);
      const double m = std::hypot(gx, gy);
      if (m == 0.0) continue;
      double o = std::atan2(gy, gx);
      if (o < 0) o += 2 * CV_PI;
      const double b = o * 18 / (2 * CV_PI);
      const int b0 = int(std::floor(b)) % 18, b1 = (b0 + 1) % 18;
      const double wb1 = b - std::floor(b);
      const double fx = (x + 0.5) / cell - 0.5, fy = (y + 0.5) / cell - 0.5;
      const int x0 = int(std::floor(fx)), y0 = int(std::floor(fy));
      for (int j = 0; j < 2; ++j) {
        for (int i = 0; i < 2; ++i) {
          const int X = x0 + i, Y = y0 + j;
          if (X < 0 || Y < 0 || X >= cx || Y >= cy) continue;
          const double w = (i ? fx - x0 : 1 - (fx - x0)) * (j ? fy - y0 : 1 - (fy - y0)) * m;
          hist[std::size_t((Y * cx + X) * 18 + b0)] += w * (1 - wb1);
          hist[std::size_t((Y * cx + X) * 18 + b1)] += w * wb1;
        }
      }
    }
  }
  auto energy = [&](int Y, int X) {
    Y = std::clamp(Y, 0, cy - 1), X = std::clamp(X, 0, cx - 1);
    double e = 0;
    for (int b = 0; b < 9; ++b) {
      const double s = hist[std::size_t((Y * cx + X) * 18 + b)] + hist[std::size_t((Y * cx + X) * 18 + b + 9)];
      e += s * s;
    }
    return e;
  };
  std::vector<cv::Mat> planes(kFhogChannels);
  for (cv::Mat& p : planes) p = cv::Mat::zeros(cy, cx, CV_64F);
  for (int Y = 0; Y < cy; ++Y) {
    for (int X = 0; X < cx; ++X) {
      double n[4];
      int k = 0;
      for (int d : {-1, 1}) {
        for (int g : {-1, 1}) n[k++] = 1 / std::sqrt(energy(Y, X) + energy(Y + d, X) + energy(Y, X + g) + energy(Y + d, X + g) + 1e-4);
      }
      const double* h = &hist[std::size_t((Y * cx + X) * 18)];
      for (int b = 0; b < 18; ++b) {
        for (int q = 0; q < 4; ++q) {
          const double v = std::min(h[b] * n[q], 0.2);
          planes[std::size_t(b)].at<double>(Y, X) += 0.5 * v;
          planes[std::size_t(27 + q)].at<double>(Y, X) += 0.2357 * v;
        }
      }
      for (int b = 0; b < 9; ++b) {
        for (int q = 0; q < 4; ++q) planes[std::size_t(18 + b)].at<double>(Y, X) += 0.5 * std::min((h[b] + h[b + 9]) * n[q], 0.2);
      }
    }
  }
  return planes;
}

TEST(Fhog, EqualsItsDefinitionComputedCellByCell) {
  cv::Mat gray;
  cv::cvtColor(testing::textured_image({70, 53}, 9), gray, cv::COLOR_BGR2GRAY);
  cv::GaussianBlur(gray, gray, {3, 3}, 0.8);  // orientations away from OpenCV's atan approximation's worst cases
  for (const int cell : {4, 3}) {
    std::vector<cv::Mat> ours;
    compute_fhog(gray, cell, ours);
    const std::vector<cv::Mat> expected = reference_fhog(gray, cell);
    ASSERT_EQ(ours.size(), expected.size());
    double worst = 0.0, total = 0.0;
    for (int c = 0; c < kFhogChannels; ++c) {
      cv::Mat ours64;
      ours[std::size_t(c)].convertTo(ours64, CV_64F);
      ASSERT_EQ(ours64.size(), expected[std::size_t(c)].size());
      worst = std::max(worst, cv::norm(ours64, expected[std::size_t(c)], cv::NORM_INF));
      total += cv::norm(ours64, expected[std::size_t(c)], cv::NORM_L1) / double(ours64.total());
    }
    // cv::cartToPolar's angle is good to about 0.3 degrees (a 60th of a bin): the votes move by that
    // much between the two bins; every other step is exact up to float rounding.
    EXPECT_LT(worst, 2e-3) << "cell " << cell;
    EXPECT_LT(total / kFhogChannels, 1e-4) << "cell " << cell;
  }
}

}  // namespace
}  // namespace superion::vision
