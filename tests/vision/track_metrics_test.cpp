#include "superion/vision/track_metrics.h"

#include <gtest/gtest.h>

#include <limits>
#include <vector>

namespace superion::vision {
namespace {

TEST(TrackMetrics, IouHandComputed) {
  EXPECT_DOUBLE_EQ(iou({0, 0, 10, 10}, {0, 0, 10, 10}), 1.0);
  EXPECT_DOUBLE_EQ(iou({0, 0, 10, 10}, {5, 0, 10, 10}), 50.0 / 150.0);
  EXPECT_DOUBLE_EQ(iou({0, 0, 10, 10}, {20, 20, 5, 5}), 0.0);
  EXPECT_DOUBLE_EQ(iou({0, 0, 0, 0}, {0, 0, 10, 10}), 0.0);
}

TEST(TrackMetrics, CenterError) {
  EXPECT_DOUBLE_EQ(center_error_px({0, 0, 10, 10}, {3, 4, 10, 10}), 5.0);
}

TEST(TrackMetrics, SuccessAucIsTheMeanOverTwentyOneThresholds) {
  // IoU 1 is above every threshold but the last (1 is not > 1): 20/21.
  EXPECT_NEAR(success_auc({1.0}), 20.0 / 21.0, 1e-12);
  // IoU 0 is above none (0 is not > 0).
  EXPECT_DOUBLE_EQ(success_auc({0.0}), 0.0);
  // IoU 0.5 is above thresholds 0 .. 0.45: 10 of 21.
  EXPECT_NEAR(success_auc({0.5}), 10.0 / 21.0, 1e-12);
  EXPECT_NEAR(success_auc({1.0, 0.0}), 10.0 / 21.0, 1e-12);
  EXPECT_DOUBLE_EQ(success_auc({}), 0.0);
}

TEST(TrackMetrics, PrecisionCountsFramesWithinTheThreshold) {
  const double inf = std::numeric_limits<double>::infinity();
  EXPECT_DOUBLE_EQ(precision_at({0.0, 20.0, 20.5, inf}, 20.0), 0.5);
  EXPECT_DOUBLE_EQ(precision_at({}, 20.0), 0.0);
}

TEST(TrackMetrics, SuccessCurveHasTwentyOnePointsWhoseMeanIsTheAuc) {
  const std::vector<double> ious{1.0, 0.0, 0.5, 0.72, 0.05, 0.3};
  const std::vector<double> curve = success_curve(ious);
  ASSERT_EQ(curve.size(), std::size_t(kSuccessThresholds));
  EXPECT_DOUBLE_EQ(curve.front(), 5.0 / 6.0);  // all but the IoU 0 frame are above 0
  EXPECT_DOUBLE_EQ(curve.back(), 0.0);         // nothing is above 1
  double sum = 0.0;
  for (std::size_t t = 0; t < curve.size(); ++t) {
    sum += curve[t];
    if (t > 0) {
      EXPECT_LE(curve[t], curve[t - 1]);
    }
  }
  EXPECT_NEAR(sum / double(curve.size()), success_auc(ious), 1e-12);
  EXPECT_EQ(success_curve({}), std::vector<double>(kSuccessThresholds, 0.0));
}

TEST(TrackMetrics, PrecisionCurveElementDIsPrecisionAtD) {
  const double inf = std::numeric_limits<double>::infinity();
  const std::vector<double> errors{0.0, 3.5, 20.0, 20.5, 49.9, inf};
  const std::vector<double> curve = precision_curve(errors);
  ASSERT_EQ(curve.size(), std::size_t(kPrecisionMaxPx + 1));
  for (int d = 0; d <= kPrecisionMaxPx; ++d) EXPECT_DOUBLE_EQ(curve[std::size_t(d)], precision_at(errors, d)) << d;
  EXPECT_DOUBLE_EQ(curve[20], 0.5);
  EXPECT_DOUBLE_EQ(curve[50], 5.0 / 6.0);  // the lost frame never counts
  EXPECT_EQ(precision_curve(errors, 5).size(), 6u);
}

}  // namespace
}  // namespace superion::vision
