// One suite for every tracker make_tracker knows: each must follow a textured patch moving over a
// textured background, and handle bad input the same way.
#include "superion/vision/tracker.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <memory>
#include <optional>
#include <opencv2/imgproc.hpp>

#include "superion/vision/quad.h"
#include "superion/vision/track_metrics.h"
#include "superion/vision/tracker_factory.h"
#include "synthetic_scene.h"

namespace superion::vision {
namespace {

class TrackerTest : public ::testing::TestWithParam<std::string> {
 protected:
  void SetUp() override {
    Result<std::unique_ptr<Tracker>> made = make_tracker(GetParam());
    ASSERT_TRUE(made.is_ok()) << made.error();
    tracker_ = std::move(made).value();
    background_ = testing::textured_image({320, 240}, 41);
    patch_ = testing::textured_image({60, 60}, 42, 60);
  }
  cv::Point position(int k) const { return {50 + 4 * k, 70 + 2 * k}; }
  cv::Mat frame(int k) const { return testing::paste(background_, patch_, position(k)); }
  cv::Rect2d truth(int k) const { return {double(position(k).x), double(position(k).y), 60, 60}; }

  std::unique_ptr<Tracker> tracker_;
  cv::Mat background_, patch_;
};

TEST_P(TrackerTest, FollowsAMovingPatch) {
  EXPECT_EQ(tracker_->name(), GetParam());
  ASSERT_TRUE(tracker_->init(frame(0), truth(0)).is_ok());
  EXPECT_TRUE(tracker_->initialized());
  double worst = 1.0;
  for (int k = 1; k <= 30; ++k) {
    const Result<TrackerUpdate> u = tracker_->update(frame(k));
    ASSERT_TRUE(u.is_ok()) << u.error();
    EXPECT_TRUE(u.value().ok) << "frame " << k;
    worst = std::min(worst, iou(u.value().box, truth(k)));
  }
  EXPECT_GT(worst, 0.6);
}

TEST_P(TrackerTest, EstimateThenLearnIsUpdate) {
  Result<std::unique_ptr<Tracker>> other = make_tracker(GetParam());
  ASSERT_TRUE(other.is_ok());
  Tracker& split = *other.value();
  ASSERT_TRUE(tracker_->init(frame(0), truth(0)).is_ok());
  ASSERT_TRUE(split.init(frame(0), truth(0)).is_ok());
  for (int k = 1; k <= 12; ++k) {
    const Result<TrackerUpdate> whole = tracker_->update(frame(k));
    // Every other frame the learning is left to the next estimate: it must not be lost.
    const Result<TrackerUpdate> half = split.estimate(frame(k));
    ASSERT_TRUE(whole.is_ok() && half.is_ok());
    if (k % 2 == 0) {
      ASSERT_TRUE(split.learn().is_ok());
    }
    EXPECT_FALSE(split.learning_pending() && k % 2 == 0);
    EXPECT_DOUBLE_EQ(whole.value().box.x, half.value().box.x) << "frame " << k;
    EXPECT_DOUBLE_EQ(whole.value().box.y, half.value().box.y) << "frame " << k;
    EXPECT_DOUBLE_EQ(whole.value().box.width, half.value().box.width) << "frame " << k;
  }
  EXPECT_TRUE(split.learn().is_ok());
  EXPECT_FALSE(split.learning_pending());
}

TEST_P(TrackerTest, AcceptsGrayAnd16BitFrames) {
  cv::Mat gray, gray16;
  cv::cvtColor(frame(0), gray, cv::COLOR_BGR2GRAY);
  gray.convertTo(gray16, CV_16U, 256.0);
  ASSERT_TRUE(tracker_->init(gray16, truth(0)).is_ok());
  cv::Mat next;
  cv::cvtColor(frame(1), next, cv::COLOR_BGR2GRAY);
  const Result<TrackerUpdate> u = tracker_->update(next);
  ASSERT_TRUE(u.is_ok()) << u.error();
  EXPECT_GT(iou(u.value().box, truth(1)), 0.5);
}

TEST_P(TrackerTest, BadInputIsAnErrorNeverACrash) {
  EXPECT_NE(tracker_->update(frame(0)).error().find("not initialised"), std::string::npos);
  EXPECT_FALSE(tracker_->init(cv::Mat{}, truth(0)).is_ok());
  EXPECT_FALSE(tracker_->init(cv::Mat(1, 1, CV_8UC3), {0, 0, 1, 1}).is_ok());
  EXPECT_FALSE(tracker_->init(frame(0), {500, 500, 20, 20}).is_ok());  // wholly outside
  EXPECT_FALSE(tracker_->init(frame(0), {10, 10, 2, 30}).is_ok());     // too thin
  EXPECT_FALSE(tracker_->init(frame(0), {std::nan(""), 10, 20, 20}).is_ok());
  EXPECT_FALSE(tracker_->initialized());

  ASSERT_TRUE(tracker_->init(frame(0), {-20, -20, 70, 70}).is_ok());  // partly outside: clipped
  EXPECT_FALSE(tracker_->update(cv::Mat{}).is_ok());
  cv::Mat smaller;
  cv::resize(frame(1), smaller, {160, 120});
  EXPECT_NE(tracker_->update(smaller).error().find("size changed"), std::string::npos);
  tracker_->reset();
  EXPECT_FALSE(tracker_->initialized());
  EXPECT_FALSE(tracker_->update(frame(1)).is_ok());
}

TEST_P(TrackerTest, ReportsABoxInsideTheFrame) {
  ASSERT_TRUE(tracker_->init(frame(0), truth(0)).is_ok());
  const cv::Mat empty_scene = background_.clone();  // the target vanishes
  for (int k = 0; k < 5; ++k) {
    const Result<TrackerUpdate> u = tracker_->update(empty_scene);
    ASSERT_TRUE(u.is_ok());
    const cv::Rect2d inside = clip_to_image(u.value().box, empty_scene.size());
    EXPECT_EQ(inside, u.value().box);
  }
}

INSTANTIATE_TEST_SUITE_P(AllTrackers, TrackerTest, ::testing::ValuesIn(tracker_names()),
                         [](const ::testing::TestParamInfo<std::string>& param_info) {
                           std::string name = param_info.param;
                           for (char& c : name) c = std::isalnum(static_cast<unsigned char>(c)) ? c : '_';
                           return name;
                         });

TEST(TrackerFactory, UnknownNameListsTheKnownOnes) {
  const Result<std::unique_ptr<Tracker>> t = make_tracker("struck-v9");
  ASSERT_FALSE(t.is_ok());
  EXPECT_NE(t.error().find("opencv-kcf"), std::string::npos) << t.error();
  EXPECT_TRUE(is_tracker_name("opencv-csrt"));
  EXPECT_FALSE(is_tracker_name(""));
}

TEST(TrackerFactory, ValidateNamesTheKey) {
  TrackerOptions o;
  o.opencv_kcf.detect_threshold = 2.0;
  try {
    o.validate();
    FAIL() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("trackers.opencv_kcf.detect_threshold"), std::string::npos) << e.what();
  }
  o = TrackerOptions{};
  o.opencv_csrt.number_of_scales = 0;
  EXPECT_THROW(o.validate(), std::invalid_argument);
  auto message = [](const TrackerOptions& options) {
    try {
      options.validate();
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string{};
  };
  o = TrackerOptions{};
  o.kcf.padding = -1.0;
  EXPECT_NE(message(o).find("trackers.kcf.padding"), std::string::npos) << message(o);
  o = TrackerOptions{};
  o.kcf.scale.number_of_scales = 32;  // must be odd
  EXPECT_NE(message(o).find("trackers.kcf.scale.number_of_scales"), std::string::npos) << message(o);
  o = TrackerOptions{};
  o.kcf.scale.sampled_scales = 16;  // must be odd
  EXPECT_NE(message(o).find("trackers.kcf.scale.sampled_scales"), std::string::npos) << message(o);
  o = TrackerOptions{};
  o.kcf.scale.sampled_scales = 35;  // more than number_of_scales
  EXPECT_NE(message(o).find("trackers.kcf.scale.sampled_scales"), std::string::npos) << message(o);
  o = TrackerOptions{};
  o.bacf.scale.max_model_area_px = 0.5 * o.bacf.scale.model_area_px;  // below the minimum area
  EXPECT_NE(message(o).find("trackers.bacf.scale.max_model_area_px"), std::string::npos) << message(o);
  o = TrackerOptions{};
  o.bacf.motion_prediction = 1.5;
  EXPECT_NE(message(o).find("trackers.bacf.motion_prediction"), std::string::npos) << message(o);
  o = TrackerOptions{};
  o.kcf.velocity_rate = 0.0;
  EXPECT_NE(message(o).find("trackers.kcf.velocity_rate"), std::string::npos) << message(o);
  o = TrackerOptions{};
  o.kcf.scale.model_area_fraction = 0.0;
  EXPECT_NE(message(o).find("trackers.kcf.scale.model_area_fraction"), std::string::npos) << message(o);
  o = TrackerOptions{};
  o.kcf.lambda = std::nan("");
  EXPECT_NE(message(o).find("trackers.kcf.lambda"), std::string::npos) << message(o);
  o = TrackerOptions{};
  o.bacf.background_aware.iterations = 0;
  EXPECT_NE(message(o).find("trackers.bacf.background_aware.iterations"), std::string::npos) << message(o);
  o = TrackerOptions{};
  o.bacf.background_aware.max_penalty = 0.5 * o.bacf.background_aware.penalty;  // below the first penalty
  EXPECT_NE(message(o).find("trackers.bacf.background_aware.max_penalty"), std::string::npos) << message(o);
  o = TrackerOptions{};
  o.bacf.background_aware.lambda = std::nan("");
  EXPECT_NE(message(o).find("trackers.bacf.background_aware.lambda"), std::string::npos) << message(o);
  o = TrackerOptions{};
  o.bacf.filter = static_cast<TranslationFilter>(7);
  EXPECT_NE(message(o).find("trackers.bacf.filter"), std::string::npos) << message(o);
  o = TrackerOptions{};
  o.kcf.min_template_size_px = 200.0;  // above template_size_px (128)
  EXPECT_NE(message(o).find("trackers.kcf.min_template_size_px"), std::string::npos) << message(o);
  o = TrackerOptions{};
  o.bacf.rotation.small_turn_deg = -1.0;
  EXPECT_NE(message(o).find("trackers.bacf.rotation.small_turn_deg"), std::string::npos) << message(o);
  o = TrackerOptions{};
  o.kcf.rotation.small_turn_deg = std::nan("");
  EXPECT_NE(message(o).find("trackers.kcf.rotation.small_turn_deg"), std::string::npos) << message(o);
  o = TrackerOptions{};
  o.kcf.rotation.sampled_angles = 31;  // more than number_of_angles (29)
  EXPECT_NE(message(o).find("trackers.kcf.rotation.sampled_angles"), std::string::npos) << message(o);
  o = TrackerOptions{};
  o.bacf.rotation.sampled_angles = 14;  // even: no middle sample
  EXPECT_NE(message(o).find("trackers.bacf.rotation.sampled_angles"), std::string::npos) << message(o);
  o = TrackerOptions{};
  o.kcf.rotation.search_step_deg = 5.0;  // below 10: too many turns to compare
  EXPECT_NE(message(o).find("trackers.kcf.rotation.search_step_deg"), std::string::npos) << message(o);
  o = TrackerOptions{};
  o.bacf.rotation.search_gate = 0.0;
  EXPECT_NE(message(o).find("trackers.bacf.rotation.search_gate"), std::string::npos) << message(o);
  o = TrackerOptions{};
  o.bacf.rotation.search_accept = std::nan("");
  EXPECT_NE(message(o).find("trackers.bacf.rotation.search_accept"), std::string::npos) << message(o);
  o = TrackerOptions{};
  o.struck.budget = 1;
  EXPECT_NE(message(o).find("trackers.struck.budget"), std::string::npos) << message(o);
  o = TrackerOptions{};
  o.struck.search_radius_px = 0.0;
  EXPECT_NE(message(o).find("trackers.struck.search_radius_px"), std::string::npos) << message(o);
  EXPECT_EQ(message(TrackerOptions{}), "");
  EXPECT_THROW(make_kcf_tracker(KcfConfig{.cell_size_px = 0}), std::invalid_argument);
}

TEST(Kcf, ReportsAPeakAndAPsrThatFallWhenTheTargetVanishes) {
  const cv::Mat background = testing::textured_image({320, 240}, 41);
  const cv::Mat patch = testing::textured_image({60, 60}, 42, 60);
  std::unique_ptr<Tracker> kcf = make_kcf_tracker();
  ASSERT_TRUE(kcf->init(testing::paste(background, patch, {100, 80}), {100, 80, 60, 60}).is_ok());
  const Result<TrackerUpdate> seen = kcf->update(testing::paste(background, patch, {104, 82}));
  ASSERT_TRUE(seen.is_ok());
  EXPECT_GT(seen.value().confidence, 0.3f);
  EXPECT_GT(seen.value().psr, 10.0f);
  const cv::Mat flat(240, 320, CV_8UC3, cv::Scalar(100, 110, 120));  // nothing to correlate with
  const Result<TrackerUpdate> gone = kcf->update(flat);
  ASSERT_TRUE(gone.is_ok());
  EXPECT_LT(gone.value().psr, seen.value().psr / 3.0f);
  EXPECT_LT(gone.value().confidence, 0.5f * seen.value().confidence);
  // Trackers without a PSR report NaN.
  std::unique_ptr<Tracker> other = make_opencv_kcf_tracker();
  ASSERT_TRUE(other->init(testing::paste(background, patch, {100, 80}), {100, 80, 60, 60}).is_ok());
  EXPECT_TRUE(std::isnan(other->update(testing::paste(background, patch, {104, 82})).value().psr));
}

// Tracker::rescale: between an estimate and its learning our KCF takes a box scaled about its
// centre, and tracks and learns at that size; outside that window, without a scale filter, or for
// a tracker that cannot, nothing changes.
TEST(Kcf, RescaleScalesTheEstimatedBoxBeforeTheModelLearns) {
  const cv::Mat background = testing::textured_image({320, 240}, 41);
  const cv::Mat patch = testing::textured_image({60, 60}, 42, 60);
  const cv::Mat first = testing::paste(background, patch, {100, 80}), next = testing::paste(background, patch, {104, 82});
  std::unique_ptr<Tracker> kcf = make_kcf_tracker();
  ASSERT_TRUE(kcf->init(first, {100, 80, 60, 60}).is_ok());
  EXPECT_TRUE(kcf->rescalable());
  EXPECT_FALSE(kcf->rescale(1.2).has_value());  // no estimate pending
  const Result<TrackerUpdate> estimate = kcf->estimate(next);
  ASSERT_TRUE(estimate.is_ok());
  EXPECT_FALSE(kcf->rescale(0.0).has_value());
  EXPECT_FALSE(kcf->rescale(std::numeric_limits<double>::quiet_NaN()).has_value());
  const std::optional<cv::Rect2d> rescaled = kcf->rescale(1.2);
  ASSERT_TRUE(rescaled.has_value());
  const cv::Rect2d& e = estimate.value().box;
  EXPECT_NEAR(rescaled->width, 1.2 * e.width, 1e-6);
  EXPECT_NEAR(rescaled->height, 1.2 * e.height, 1e-6);
  EXPECT_NEAR(rescaled->x + 0.5 * rescaled->width, e.x + 0.5 * e.width, 1e-6);
  EXPECT_NEAR(rescaled->y + 0.5 * rescaled->height, e.y + 0.5 * e.height, 1e-6);
  ASSERT_TRUE(kcf->learn().is_ok());
  EXPECT_FALSE(kcf->rescale(1.2).has_value());  // learnt: nothing pending
  // The next frame is searched from the new size: the box is larger than a twin tracker's that was
  // not rescaled (the scale filter then pulls it back towards the target's size: 64.6 px here,
  // from 71.3, where the twin's is 59.2).
  std::unique_ptr<Tracker> twin = make_kcf_tracker();
  ASSERT_TRUE(twin->init(first, {100, 80, 60, 60}).is_ok());
  ASSERT_TRUE(twin->update(next).is_ok());
  const Result<TrackerUpdate> after = kcf->update(next), twin_after = twin->update(next);
  ASSERT_TRUE(after.is_ok() && twin_after.is_ok());
  EXPECT_GT(after.value().box.width, 1.05 * twin_after.value().box.width) << twin_after.value().box.width;
  // Without a scale filter, and for a tracker that cannot rescale: nothing.
  KcfConfig fixed;
  fixed.scale.enabled = false;
  std::unique_ptr<Tracker> plain = make_kcf_tracker(fixed);
  ASSERT_TRUE(plain->init(first, {100, 80, 60, 60}).is_ok());
  ASSERT_TRUE(plain->estimate(next).is_ok());
  EXPECT_FALSE(plain->rescalable());
  EXPECT_FALSE(plain->rescale(1.2).has_value());
  std::unique_ptr<Tracker> csrt = std::move(make_tracker("opencv-csrt")).value();
  ASSERT_TRUE(csrt->init(first, {100, 80, 60, 60}).is_ok());
  ASSERT_TRUE(csrt->estimate(next).is_ok());
  EXPECT_FALSE(csrt->rescale(1.2).has_value());
}

// A frame on which the target is hidden: hold() undoes the estimate (the box goes back, moved on
// by the predicted motion when the tracker predicts one) and drops the frame's learning, so the
// model does not take in what covers the target.
TEST(Kcf, HoldUndoesTheEstimateAndItsLearning) {
  const cv::Mat background = testing::textured_image({320, 240}, 41);
  const cv::Mat patch = testing::textured_image({60, 60}, 42, 60);
  const cv::Mat cover = testing::textured_image({72, 72}, 43, 120);  // another texture in front
  const auto at = [&](int k) { return cv::Point{100 + 4 * k, 80}; };
  const auto frame = [&](int k) { return testing::paste(background, patch, at(k)); };
  const auto covered = [&](int k) { return testing::paste(frame(k), cover, at(k) - cv::Point{6, 6}); };
  for (const bool predicts : {false, true}) {
    SCOPED_TRACE(predicts ? "bacf (motion prediction)" : "kcf");
    const KcfConfig config = predicts ? bacf_config() : KcfConfig{};
    std::unique_ptr<Tracker> kcf = make_kcf_tracker(config), twin = make_kcf_tracker(config);
    ASSERT_TRUE(kcf->init(frame(0), {100, 80, 60, 60}).is_ok());
    ASSERT_TRUE(twin->init(frame(0), {100, 80, 60, 60}).is_ok());
    EXPECT_TRUE(kcf->holdable());
    EXPECT_FALSE(kcf->hold().has_value());  // no estimate pending
    cv::Rect2d last;
    for (int k = 1; k <= 6; ++k) {
      const Result<TrackerUpdate> u = kcf->update(frame(k));
      ASSERT_TRUE(u.is_ok() && twin->update(frame(k)).is_ok());
      last = u.value().box;
    }
    ASSERT_TRUE(kcf->estimate(covered(7)).is_ok());
    const std::optional<cv::Rect2d> held = kcf->hold();
    ASSERT_TRUE(held.has_value());
    EXPECT_FALSE(kcf->learning_pending());
    EXPECT_FALSE(kcf->hold().has_value());  // undone once
    EXPECT_DOUBLE_EQ(held->width, last.width);
    EXPECT_DOUBLE_EQ(held->height, last.height);
    const double moved = held->x - last.x;
    if (predicts) {
      EXPECT_GT(moved, 0.5);  // on along the target's motion, 4 px a frame (smoothed)
      EXPECT_LT(moved, 4.5);
    } else {
      EXPECT_DOUBLE_EQ(moved, 0.0);
    }
    // The twin learns the covered frame; the held tracker does not: on the next frame, with the
    // target in view again, its peak is the higher.
    ASSERT_TRUE(twin->update(covered(7)).is_ok());
    const Result<TrackerUpdate> after = kcf->update(frame(8)), twin_after = twin->update(frame(8));
    ASSERT_TRUE(after.is_ok() && twin_after.is_ok());
    EXPECT_GT(after.value().confidence, twin_after.value().confidence);
    EXPECT_GT(iou(after.value().box, {double(at(8).x), double(at(8).y), 60, 60}), 0.7);
  }
  // A tracker that learns within its estimate cannot undo it.
  std::unique_ptr<Tracker> csrt = std::move(make_tracker("opencv-csrt")).value();
  ASSERT_TRUE(csrt->init(frame(0), {100, 80, 60, 60}).is_ok());
  ASSERT_TRUE(csrt->estimate(frame(1)).is_ok());
  EXPECT_FALSE(csrt->holdable());
  EXPECT_FALSE(csrt->hold().has_value());
}

// A target that jumped far out of the tracker's window (shown again elsewhere): relocated there,
// our KCF finds it on the next frame with the model it had, at the size it was given. Bad boxes
// change nothing.
TEST(Kcf, RelocateMovesTheSearchAndKeepsTheModel) {
  const cv::Mat background = testing::textured_image({480, 360}, 44);
  const cv::Mat patch = testing::textured_image({60, 60}, 45, 60);
  const auto frame = [&](cv::Point at) { return testing::paste(background, patch, at); };
  std::unique_ptr<Tracker> kcf = make_kcf_tracker(bacf_config());
  EXPECT_FALSE(kcf->relocate({300, 200, 60, 60}).has_value());  // not initialised
  ASSERT_TRUE(kcf->init(frame({60, 60}), {60, 60, 60, 60}).is_ok());
  for (int k = 1; k <= 4; ++k) ASSERT_TRUE(kcf->update(frame({60 + 3 * k, 60})).is_ok());
  const cv::Point there{330, 240};  // 260 px away: far outside the padded window
  const Result<TrackerUpdate> lost = kcf->estimate(frame(there));
  ASSERT_TRUE(lost.is_ok());
  EXPECT_LT(iou(lost.value().box, {double(there.x), double(there.y), 60, 60}), 0.01);
  EXPECT_FALSE(kcf->relocate({std::nan(""), 0, 60, 60}).has_value());
  EXPECT_FALSE(kcf->relocate({300, 200, 0, 60}).has_value());
  EXPECT_TRUE(kcf->learning_pending());  // the bad boxes changed nothing
  // Off by 8 px, as the colour search's coarse box may be, and 10 % too large.
  const std::optional<cv::Rect2d> moved = kcf->relocate({there.x - 11.0, there.y + 5.0, 66, 66});
  ASSERT_TRUE(moved.has_value());
  EXPECT_FALSE(kcf->learning_pending());  // the estimate elsewhere is not learnt
  EXPECT_NEAR(moved->x + 0.5 * moved->width, there.x - 11.0 + 33.0, 1e-6);
  EXPECT_NEAR(moved->width, 66.0, 1.0);
  const Result<TrackerUpdate> found = kcf->update(frame(there));
  ASSERT_TRUE(found.is_ok());
  EXPECT_GT(iou(found.value().box, {double(there.x), double(there.y), 60, 60}), 0.75);
  EXPECT_GT(found.value().psr, 8.0);
  // Trackers that learn within their estimate are not moved.
  std::unique_ptr<Tracker> csrt = std::move(make_tracker("opencv-csrt")).value();
  ASSERT_TRUE(csrt->init(frame({60, 60}), {60, 60, 60, 60}).is_ok());
  EXPECT_FALSE(csrt->relocate({300, 200, 60, 60}).has_value());
}


// A textured target turning in the image plane by 1.5 degrees a frame (a down-looking camera on a
// yawing vehicle) while it drifts: with the rotation filter the tracker reports the turn, and its
// corners follow the target's; without it the box stays upright. Small turns taken in part
// (small_turn_deg 15) hold the corners back at first, but the turn comes through.
TEST(Kcf, TheRotationFilterFollowsATargetTurningInThePlane) {
  const cv::Mat background = testing::textured_image({480, 360}, 46);
  const cv::Mat patch = testing::textured_image({90, 54}, 47, 60);
  const double step = 1.5 * CV_PI / 180.0;
  const auto centre = [](int k) { return cv::Point2d{200.0 + 1.5 * k, 170.0 + 0.5 * k}; };
  const auto frame = [&](int k) { return testing::paste_turned(background, patch, centre(k), k * step); };
  const auto truth = [&](int k) { return OrientedBox{centre(k), {90.0, 54.0}, k * step}; };
  for (const double small_turn_deg : {0.0, 15.0, -1.0}) {  // -1: no rotation filter
    SCOPED_TRACE(small_turn_deg);
    const bool rotation = small_turn_deg >= 0.0;
    KcfConfig config = bacf_config();
    config.rotation.enabled = rotation;
    config.rotation.small_turn_deg = std::max(0.0, small_turn_deg);
    std::unique_ptr<Tracker> kcf = make_kcf_tracker(config);
    ASSERT_TRUE(kcf->init(frame(0), {155.0, 143.0, 90.0, 54.0}).is_ok());
    double worst_corner = 0.0, last_corner = 0.0;
    constexpr int kFrames = 40;  // 60 degrees
    for (int k = 1; k <= kFrames; ++k) {
      const Result<TrackerUpdate> u = kcf->update(frame(k));
      ASSERT_TRUE(u.is_ok()) << u.error();
      const std::optional<OrientedBox> o = kcf->oriented();
      ASSERT_EQ(o.has_value(), rotation);
      const Quad corners = o ? box_corners(*o) : box_corners(u.value().box);
      last_corner = mean_corner_distance(corners, box_corners(truth(k)));
      worst_corner = std::max(worst_corner, last_corner);
      if (o) {
        // The update's box is the upright box of the ellipse inscribed in the turned box.
        const cv::Size2d bound = ellipse_bounding_size(o->size, o->angle);
        EXPECT_NEAR(u.value().box.x, o->centre.x - 0.5 * bound.width, 1e-6);
        EXPECT_NEAR(u.value().box.width, bound.width, 1e-6);
      }
    }
    if (rotation) {
      EXPECT_NEAR(kcf->oriented()->angle, kFrames * step, 3.0 * CV_PI / 180.0);
      EXPECT_LT(last_corner, 3.0);  // 0.8-0.9 px in both
      EXPECT_LT(worst_corner, small_turn_deg > 0.0 ? 10.0 : 6.0);  // measured 6.1 and 0.9 px
    } else {
      EXPECT_GT(last_corner, 15.0);  // an upright box's corners are far from a target turned 60 degrees
    }
  }
}

TEST(Kcf, InitOnATurnedBoxStartsAtItsAngleWhenItEstimatesTheRotation) {
  const cv::Mat background = testing::textured_image({480, 360}, 48);
  const cv::Mat patch = testing::textured_image({90, 54}, 49, 60);
  const double turn = 20.0 * CV_PI / 180.0;
  const OrientedBox box{{240.0, 180.0}, {90.0, 54.0}, turn};
  const cv::Mat frame = testing::paste_turned(background, patch, box.centre, turn);
  KcfConfig config = bacf_config();
  config.rotation.enabled = true;
  std::unique_ptr<Tracker> turning = make_kcf_tracker(config);
  EXPECT_TRUE(turning->rotates());
  ASSERT_TRUE(turning->init(frame, box).is_ok());
  ASSERT_TRUE(turning->oriented().has_value());
  EXPECT_NEAR(turning->oriented()->angle, turn, 1e-9);
  EXPECT_LT(mean_corner_distance(box_corners(*turning->oriented()), box_corners(box)), 1e-6);
  const Result<TrackerUpdate> next = turning->update(frame);
  ASSERT_TRUE(next.is_ok());
  EXPECT_NEAR(turning->oriented()->angle, turn, 1.0 * CV_PI / 180.0);  // it stays where it started
  // Moved elsewhere (the colour search's upright box of the same size as its own), it keeps its
  // turn and size.
  const cv::Rect2d upright_box = next.value().box;
  const double angle_before = turning->oriented()->angle;
  const std::optional<cv::Rect2d> moved = turning->relocate(upright_box + cv::Point2d{-40.0, 10.0});
  ASSERT_TRUE(moved.has_value());
  EXPECT_NEAR(moved->width, upright_box.width, 0.5);
  EXPECT_EQ(turning->oriented()->angle, angle_before);
  EXPECT_NEAR(turning->oriented()->size.width, 90.0, 1.5);  // not its upright box's width, 87 px
  // Bad turned boxes are errors, and leave the tracker uninitialised.
  EXPECT_FALSE(turning->init(frame, OrientedBox{{240.0, 180.0}, {90.0, 54.0}, std::nan("")}).is_ok());
  EXPECT_FALSE(turning->initialized());
  EXPECT_FALSE(turning->init(frame, OrientedBox{{240.0, 180.0}, {3.0, 54.0}, turn}).is_ok());
  EXPECT_FALSE(turning->init(frame, OrientedBox{{-200.0, 180.0}, {90.0, 54.0}, turn}).is_ok());  // out of the frame
  // A tracker that does not estimate the rotation starts on the upright bounding box.
  std::unique_ptr<Tracker> upright = make_kcf_tracker(bacf_config());
  EXPECT_FALSE(upright->rotates());
  ASSERT_TRUE(upright->init(frame, box).is_ok());
  EXPECT_FALSE(upright->oriented().has_value());
  const Result<TrackerUpdate> first = upright->update(frame);
  ASSERT_TRUE(first.is_ok());
  EXPECT_GT(iou(first.value().box, bounding_box(box_corners(box))), 0.9);
}

// A target turning on past half a turn (started at 170 degrees, 1.5 degrees a frame for 20
// frames): the angle wraps to (-180, 180] and the corners go on following, where a bound at 180
// degrees would hold the box there.
TEST(Kcf, ATurnPastHalfATurnWraps) {
  const cv::Mat background = testing::textured_image({480, 360}, 58);
  const cv::Mat patch = testing::textured_image({90, 54}, 59, 60);
  const double deg = CV_PI / 180.0;
  const cv::Point2d centre{240.0, 180.0};
  const auto turn_at = [&](int k) { return (170.0 + 1.5 * k) * deg; };
  const auto frame = [&](int k) { return testing::paste_turned(background, patch, centre, turn_at(k)); };
  KcfConfig config = bacf_config();
  config.rotation.enabled = true;
  std::unique_ptr<Tracker> kcf = make_kcf_tracker(config);
  ASSERT_TRUE(kcf->init(frame(0), OrientedBox{centre, {90.0, 54.0}, turn_at(0)}).is_ok());
  for (int k = 1; k <= 20; ++k) {
    ASSERT_TRUE(kcf->update(frame(k)).is_ok());
    const OrientedBox o = *kcf->oriented();
    EXPECT_GT(o.angle, -CV_PI);
    EXPECT_LE(o.angle, CV_PI);
    EXPECT_LT(mean_corner_distance(box_corners(o), box_corners(OrientedBox{centre, {90.0, 54.0}, turn_at(k)})), 4.0) << k;
  }
  EXPECT_NEAR(kcf->oriented()->angle, std::remainder(turn_at(20), 2.0 * CV_PI), 3.0 * deg);  // -160 degrees
}

// With small_turn_deg, the turn the tracker takes (its samples, its corners, its upright box) is
// a (1 - exp(-(a / small_turn)^2)) of the rotation filter's estimate a: almost nothing of 3 degrees,
// all of 40. The estimate itself stays where it is, so the turn taken does not shrink frame by frame.
TEST(Kcf, SmallTurnsAreTakenOnlyInPart) {
  const cv::Mat background = testing::textured_image({480, 360}, 52);
  const cv::Mat patch = testing::textured_image({90, 54}, 53, 60);
  const double deg = CV_PI / 180.0;
  for (const double turn_deg : {3.0, 40.0}) {
    SCOPED_TRACE(turn_deg);
    const OrientedBox box{{240.0, 180.0}, {90.0, 54.0}, turn_deg * deg};
    const cv::Mat frame = testing::paste_turned(background, patch, box.centre, box.angle);
    KcfConfig config = bacf_config();
    config.rotation.enabled = true;
    config.rotation.small_turn_deg = 15.0;
    std::unique_ptr<Tracker> kcf = make_kcf_tracker(config);
    ASSERT_TRUE(kcf->init(frame, box).is_ok());
    const double r = turn_deg / 15.0;
    const double taken = turn_deg * (1.0 - std::exp(-r * r)) * deg;  // 0.118 and 39.97 degrees
    ASSERT_TRUE(kcf->oriented().has_value());
    EXPECT_NEAR(kcf->oriented()->angle, taken, 1e-9);
    for (int k = 0; k < 3; ++k) {
      const Result<TrackerUpdate> u = kcf->update(frame);
      ASSERT_TRUE(u.is_ok()) << u.error();
      EXPECT_NEAR(kcf->oriented()->angle, taken, 0.5 * deg) << k;
      // The upright box is the taken turn's: 3 degrees widen the 90 x 54 box by less than a pixel.
      const cv::Size2d bound = ellipse_bounding_size(kcf->oriented()->size, kcf->oriented()->angle);
      EXPECT_NEAR(u.value().box.width, bound.width, 1e-6);
      if (turn_deg < 10.0) {
        EXPECT_LT(u.value().box.width, 91.5);
      }
    }
  }
}

// A turn of 3 degrees a frame for half a turn, with DAT's small turns taken in part, over the
// eighteenth session's range of +-16 degrees (17 turns): the 1-D
// correlation over the turns finds only part of each frame's turn, so without the turn prediction
// the angle falls behind beyond the turns sampled and the target is lost from the turned samples
// (measured: 154 degrees behind at the end, the centre 44 px off); with it the angle stays with
// the target (0.25 degrees behind, the centre within 0.3 px).
TEST(Kcf, AFastTurnIsFollowedByPredictingIt) {
  const cv::Mat background = testing::textured_image({480, 360}, 54);
  const cv::Mat patch = testing::textured_image({90, 54}, 55, 60);
  const double deg = CV_PI / 180.0;
  const double step = 3.0 * deg;
  const auto centre = [](int k) { return cv::Point2d{200.0 + 1.5 * k, 170.0 + 0.5 * k}; };
  const auto frame = [&](int k) { return testing::paste_turned(background, patch, centre(k), k * step); };
  for (const double prediction : {1.0, 0.0}) {
    SCOPED_TRACE(prediction);
    KcfConfig config = bacf_config();
    config.rotation.enabled = true;
    config.rotation.small_turn_deg = 15.0;
    config.rotation.prediction = prediction;
    // The eighteenth session's range, +-16 degrees: with the default +-28 the wider range alone
    // follows 3 degrees a frame (Kcf.ATurnThatStartsAtOnceIsCaught needs both at 9).
    config.rotation.number_of_angles = 17;
    config.rotation.sampled_angles = 17;
    // Without the turn search, which finds the turn again (without the prediction: 8.7 degrees
    // behind at the end, the centre 0.7 px off).
    config.rotation.search_step_deg = 0.0;
    std::unique_ptr<Tracker> kcf = make_kcf_tracker(config);
    ASSERT_TRUE(kcf->init(frame(0), {155.0, 143.0, 90.0, 54.0}).is_ok());
    constexpr int kFrames = 60;  // 180 degrees
    for (int k = 1; k <= kFrames; ++k) ASSERT_TRUE(kcf->update(frame(k)).is_ok()) << k;
    const double behind = std::abs(std::remainder(kFrames * step - kcf->oriented()->angle, 2.0 * CV_PI));
    if (prediction > 0.0) {
      EXPECT_LT(behind, 5.0 * deg);
      EXPECT_LT(cv::norm(kcf->oriented()->centre - centre(kFrames)), 3.0);
    } else {
      EXPECT_GT(behind, 90.0 * deg);
      EXPECT_GT(cv::norm(kcf->oriented()->centre - centre(kFrames)), 20.0);
    }
  }
}

// The turn prediction feeds the filter's own estimate back: it must not set a still target
// turning. A target that does not turn, under fresh sensor noise on every frame, keeps its angle.
TEST(Kcf, TheTurnPredictionLeavesAStillTargetUpright) {
  const cv::Mat background = testing::textured_image({480, 360}, 56);
  const cv::Mat patch = testing::textured_image({90, 54}, 57, 60);
  const cv::Mat scene = testing::paste(background, patch, {195, 153});
  KcfConfig config = bacf_config();
  config.rotation.enabled = true;
  std::unique_ptr<Tracker> kcf = make_kcf_tracker(config);
  ASSERT_TRUE(kcf->init(scene, {195.0, 153.0, 90.0, 54.0}).is_ok());
  cv::RNG rng(58);
  double widest = 0.0;
  for (int k = 1; k <= 60; ++k) {
    cv::Mat noise(scene.size(), CV_16SC3), noisy;
    rng.fill(noise, cv::RNG::NORMAL, 0.0, 12.0);
    cv::add(scene, noise, noisy, cv::noArray(), CV_8UC3);
    ASSERT_TRUE(kcf->update(noisy).is_ok()) << k;
    widest = std::max(widest, std::abs(kcf->oriented()->angle));
  }
  EXPECT_LT(widest, 1.0 * CV_PI / 180.0);
}

// A frame without features (a uniform one: the camera covered, a flash) gives the rotation
// filter (fHOG only) a flat response: the box keeps its turn instead of jumping to the end of the
// turns sampled. (The scale filter's samples also have the cells' colour, never all flat.)
TEST(Kcf, AFeaturelessFrameLeavesTheTurnAsItIs) {
  const cv::Mat background = testing::textured_image({480, 360}, 50);
  const cv::Mat patch = testing::textured_image({90, 54}, 51, 60);
  KcfConfig config = bacf_config();
  config.rotation.enabled = true;
  std::unique_ptr<Tracker> kcf = make_kcf_tracker(config);
  const cv::Rect2d box{195.0, 153.0, 90.0, 54.0};
  ASSERT_TRUE(kcf->init(testing::paste(background, patch, {195, 153}), box).is_ok());
  const cv::Mat flat(background.size(), background.type(), cv::Scalar::all(128));
  for (int k = 0; k < 3; ++k) {
    const Result<TrackerUpdate> u = kcf->update(flat);
    ASSERT_TRUE(u.is_ok()) << u.error();
    ASSERT_TRUE(kcf->oriented().has_value());
    EXPECT_NEAR(kcf->oriented()->angle, 0.0, 1e-12) << k;
  }
}

// A turn that starts at once, at 9 degrees a frame after five still frames, on a textured target
// and on a thin one (as small as Crossing's pedestrian). The rotation filter finds a turn between
// two frames only in about the inner third of its range, and the turn prediction builds up from
// what it finds. Over +-28 degrees (the default) with the prediction the turn is caught within a
// few frames: measured 4.0 and 0.0 degrees behind after 10 turning frames, within 2.8 degrees
// from then on. Over +-16 degrees (17 turns, the eighteenth session's range) it is not: 90 and 70
// degrees behind after 10 frames. Nor is it without the prediction: 59 and 29 degrees behind, and
// then lost.
TEST(Kcf, ATurnThatStartsAtOnceIsCaught) {
  const cv::Mat background = testing::textured_image({480, 360}, 54);
  const double deg = CV_PI / 180.0;
  constexpr double kStep = 9.0;
  constexpr int kStill = 5;
  enum class Variant { wide, narrow, unpredicted };
  for (const cv::Size size : {cv::Size{90, 54}, cv::Size{20, 56}}) {
    const cv::Mat patch = testing::textured_image(size, 55, size.area() / 80);
    const auto centre = [](int k) { return cv::Point2d{200.0 + 1.5 * k, 170.0 + 0.5 * k}; };
    const auto turn = [&](int k) { return std::max(0, k - kStill) * kStep * deg; };
    const auto frame = [&](int k) { return testing::paste_turned(background, patch, centre(k), turn(k)); };
    for (const Variant variant : {Variant::wide, Variant::narrow, Variant::unpredicted}) {
      SCOPED_TRACE(cv::format("%dx%d, variant %d", size.width, size.height, int(variant)));
      KcfConfig config = bacf_config();
      config.rotation.enabled = true;
      config.rotation.small_turn_deg = 15.0;  // as in DAT
      if (variant == Variant::narrow) {
        config.rotation.number_of_angles = 17;
        config.rotation.sampled_angles = 17;
      }
      if (variant == Variant::unpredicted) config.rotation.prediction = 0.0;
      if (variant != Variant::wide) config.rotation.search_step_deg = 0.0;  // the filter's own catch
      std::unique_ptr<Tracker> kcf = make_kcf_tracker(config);
      const cv::Point2d c0 = centre(0);
      ASSERT_TRUE(kcf->init(frame(0), {c0.x - 0.5 * size.width, c0.y - 0.5 * size.height, double(size.width),
                                       double(size.height)})
                      .is_ok());
      double worst_late = 0.0, at_ten = 0.0;
      for (int k = 1; k <= kStill + 30; ++k) {
        ASSERT_TRUE(kcf->update(frame(k)).is_ok()) << k;
        const double behind = std::abs(std::remainder(turn(k) - kcf->oriented()->angle, 2.0 * CV_PI));
        if (k == kStill + 10) at_ten = behind;
        if (k > kStill + 10) worst_late = std::max(worst_late, behind);
      }
      if (variant == Variant::wide) {
        EXPECT_LT(at_ten, 6.0 * deg);
        EXPECT_LT(worst_late, 5.0 * deg);
        EXPECT_LT(cv::norm(kcf->oriented()->centre - centre(kStill + 30)), 3.0);
      } else {
        EXPECT_GT(worst_late, 90.0 * deg);
      }
    }
  }
}

// A turn the rotation filter cannot follow: the target, still for five frames, is turned upside
// down at once, far beyond the filter's +-28 degrees, and stays so while it drifts. The turn search
// finds the turn again (measured 0.6 and 0.3 degrees off from the 11th turned frame on); without
// it the angle stays where the filter left it, 180 degrees off. (An abrupt turn of 45-150 degrees
// mostly moves the translation filter's centre off the target as well, 8-36 px, and the search,
// which compares the views at that centre, then finds nothing better: docs/vision.md, "A turn lost
// and found".)
TEST(Kcf, ATurnLostIsFoundAgainByTheTurnSearch) {
  const cv::Mat background = testing::textured_image({480, 360}, 60);
  const double deg = CV_PI / 180.0;
  constexpr double kTurn = 180.0;
  constexpr int kStill = 5;
  for (const cv::Size size : {cv::Size{90, 54}, cv::Size{20, 56}}) {
    const cv::Mat patch = testing::textured_image(size, 61, size.area() / 80);
    const auto centre = [](int k) { return cv::Point2d{200.0 + 1.0 * k, 170.0 + 0.5 * k}; };
    const auto turn = [&](int k) { return k > kStill ? kTurn * deg : 0.0; };
    const auto frame = [&](int k) { return testing::paste_turned(background, patch, centre(k), turn(k)); };
    for (const bool search : {true, false}) {
      SCOPED_TRACE(cv::format("%dx%d, %s", size.width, size.height, search ? "search" : "no search"));
      KcfConfig config = bacf_config();
      config.rotation.enabled = true;
      config.rotation.small_turn_deg = 15.0;  // as in DAT
      if (!search) config.rotation.search_step_deg = 0.0;
      std::unique_ptr<Tracker> kcf = make_kcf_tracker(config);
      const cv::Point2d c0 = centre(0);
      ASSERT_TRUE(kcf->init(frame(0), {c0.x - 0.5 * size.width, c0.y - 0.5 * size.height, double(size.width),
                                       double(size.height)})
                      .is_ok());
      double worst_late = 0.0;
      for (int k = 1; k <= kStill + 30; ++k) {
        ASSERT_TRUE(kcf->update(frame(k)).is_ok()) << k;
        const double behind = std::abs(std::remainder(turn(k) - kcf->oriented()->angle, 2.0 * CV_PI));
        if (k > kStill + 10) worst_late = std::max(worst_late, behind);
      }
      if (search) {
        EXPECT_LT(worst_late, 5.0 * deg);
        EXPECT_LT(cv::norm(kcf->oriented()->centre - centre(kStill + 30)), 3.0);
      } else {
        EXPECT_GT(worst_late, 60.0 * deg);
      }
    }
  }
}

}  // namespace
}  // namespace superion::vision
