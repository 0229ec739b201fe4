#include "superion/vision/quad.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace superion::vision {
namespace {

TEST(Quad, BoxCornersAreClockwiseFromTopLeft) {
  const Quad q = box_corners({10, 20, 30, 40});
  EXPECT_EQ(q[0], (cv::Point2d{10, 20}));
  EXPECT_EQ(q[1], (cv::Point2d{40, 20}));
  EXPECT_EQ(q[2], (cv::Point2d{40, 60}));
  EXPECT_EQ(q[3], (cv::Point2d{10, 60}));
  EXPECT_DOUBLE_EQ(signed_area(q), 1200.0);
  EXPECT_TRUE(is_convex_clockwise(q));
}

TEST(Quad, FlippedFoldedAndNonFiniteQuadsAreNotConvexClockwise) {
  const Quad box = box_corners({0, 0, 10, 10});
  const Quad mirrored{box[1], box[0], box[3], box[2]};                       // left-right flip
  const Quad bow_tie{box[0], box[1], box[3], box[2]};                        // self-intersecting
  const Quad dart{box[0], cv::Point2d{5, 8}, box[2], box[3]};               // one reflex corner
  Quad with_nan = box;
  with_nan[2].x = std::numeric_limits<double>::quiet_NaN();
  EXPECT_FALSE(is_convex_clockwise(mirrored));
  EXPECT_LT(signed_area(mirrored), 0.0);
  EXPECT_FALSE(is_convex_clockwise(bow_tie));
  EXPECT_FALSE(is_convex_clockwise(dart));
  EXPECT_FALSE(is_convex_clockwise(with_nan));
}

TEST(Quad, ProjectAppliesTheHomography) {
  const cv::Matx33d H{2, 0, 5, 0, 3, -1, 0, 0, 1};
  const Quad q = project(H, box_corners({1, 1, 1, 1}));
  EXPECT_EQ(q[0], (cv::Point2d{7, 2}));
  EXPECT_EQ(q[2], (cv::Point2d{9, 5}));
}

TEST(Quad, BoundingBoxAndClipping) {
  const Quad q{cv::Point2d{5, -3}, cv::Point2d{50, 2}, cv::Point2d{45, 30}, cv::Point2d{-4, 25}};
  const cv::Rect2d box = bounding_box(q);
  EXPECT_EQ(box, (cv::Rect2d{-4, -3, 54, 33}));
  EXPECT_EQ(clip_to_image(box, {40, 20}), (cv::Rect2d{0, 0, 40, 20}));
  EXPECT_EQ(clip_to_image({50, 50, 10, 10}, {40, 20}).area(), 0.0);
  EXPECT_EQ(clip_to_image({std::numeric_limits<double>::quiet_NaN(), 0, 5, 5}, {40, 20}).area(), 0.0);
}

// The upright box of a turned box, and of the ellipse inscribed in it: equal at quarter turns, the
// ellipse's within the box's otherwise, and a square's ellipse (a disc) the same at every turn.
TEST(Quad, TheUprightBoundsOfATurnedBoxAndOfItsEllipse) {
  const cv::Size2d size{40.0, 10.0};
  for (const double quarter : {0.0, 0.5 * CV_PI, CV_PI}) {
    const cv::Size2d box = bounding_size(size, quarter), ellipse = ellipse_bounding_size(size, quarter);
    EXPECT_NEAR(box.width, ellipse.width, 1e-9);
    EXPECT_NEAR(box.height, ellipse.height, 1e-9);
  }
  const double turn = CV_PI / 4.0;
  const cv::Size2d box = bounding_size(size, turn), ellipse = ellipse_bounding_size(size, turn);
  EXPECT_NEAR(box.width, 50.0 / std::sqrt(2.0), 1e-9);  // (40 + 10) cos 45
  EXPECT_NEAR(ellipse.width, std::sqrt((1600.0 + 100.0) / 2.0), 1e-9);
  EXPECT_LT(ellipse.width, box.width);
  // The extreme points of the turned ellipse lie on it: x = a cos t cos u - b sin t sin u, at most
  // the half-width (sampled).
  double widest = 0.0;
  for (int k = 0; k < 3600; ++k) {
    const double u = 2.0 * CV_PI * k / 3600.0;
    widest = std::max(widest, std::abs(20.0 * std::cos(turn) * std::cos(u) - 5.0 * std::sin(turn) * std::sin(u)));
  }
  EXPECT_NEAR(2.0 * widest, ellipse.width, 1e-3);
  const cv::Size2d disc = ellipse_bounding_size({30.0, 30.0}, 0.3);
  EXPECT_NEAR(disc.width, 30.0, 1e-9);
  EXPECT_NEAR(disc.height, 30.0, 1e-9);
}

TEST(Quad, MeanCornerDistance) {
  const Quad a = box_corners({0, 0, 10, 10});
  Quad b = a;
  for (cv::Point2d& p : b) p += cv::Point2d{3, 4};
  EXPECT_DOUBLE_EQ(mean_corner_distance(a, b), 5.0);
}

}  // namespace
}  // namespace superion::vision
