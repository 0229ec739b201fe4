// DAT, the detect-and-track state machine, on generated sequences: a textured target moving over
// a textured background, occluded, reappearing elsewhere, resized, and fed bad frames.
#include "superion/vision/target_tracker.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>
#include <thread>

#include "superion/vision/track_metrics.h"
#include "synthetic_scene.h"

namespace superion::vision {
namespace {

class Scene {
 public:
  Scene() : background_(testing::textured_image({480, 360}, 51)), target_(testing::textured_image({160, 120}, 52, 160)) {}
  cv::Mat frame(cv::Point at) const { return testing::paste(background_, target_, at); }
  cv::Mat occluded(cv::Point at) const {  // a flat occluder covers the target and more
    cv::Mat f = frame(at);
    cv::rectangle(f, cv::Rect{at - cv::Point{10, 10}, target_.size() + cv::Size{20, 20}}, cv::Scalar(128, 128, 128),
                  cv::FILLED);
    return f;
  }
  static cv::Rect2d box(cv::Point at) { return {double(at.x), double(at.y), 160, 120}; }

 private:
  cv::Mat background_, target_;
};

TargetTrackerConfig config_with(const std::string& tracker) {
  TargetTrackerConfig c;
  c.tracker = tracker;
  return c;
}

class DatTest : public ::testing::TestWithParam<std::string> {
 protected:
  Scene scene_;
};

TEST_P(DatTest, TracksAMovingTarget) {
  TargetTracker dat(config_with(GetParam()));
  const Result<TrackFrame> first = dat.start(scene_.frame({100, 80}), Scene::box({100, 80}));
  ASSERT_TRUE(first.is_ok()) << first.error();
  EXPECT_EQ(first.value().mode, TrackMode::track);
  EXPECT_TRUE(dat.model_quality().textured);
  for (int k = 1; k <= 12; ++k) {
    const cv::Point at{100 + 3 * k, 80 + 2 * k};
    const TrackFrame r = dat.process(scene_.frame(at));
    ASSERT_TRUE(r.has_target()) << "frame " << k << ": " << r.note;
    EXPECT_EQ(r.mode, TrackMode::track);
    EXPECT_GT(iou(r.box, Scene::box(at)), 0.6) << "frame " << k;
    // The box is the corners' bounding box, or for our KCF, which turns them, that of the ellipse
    // inscribed in them: about the same centre and within it.
    const cv::Rect2d bound = bounding_box(r.corners);
    EXPECT_NEAR(r.box.x + 0.5 * r.box.width, bound.x + 0.5 * bound.width, 1e-6);
    EXPECT_NEAR(r.box.y + 0.5 * r.box.height, bound.y + 0.5 * bound.height, 1e-6);
    EXPECT_LE(r.box.width, bound.width + 1e-6);
    EXPECT_LE(r.box.height, bound.height + 1e-6);
    if (GetParam() != "kcf" && GetParam() != "bacf") {
      EXPECT_EQ(bound, r.box);
    }
    EXPECT_TRUE(std::isfinite(r.phog_distance));
    EXPECT_LE(r.phog_distance, dat.config().phog_loss_threshold);
    EXPECT_EQ(r.image_size, (cv::Size{480, 360}));
    EXPECT_GT(r.processing_time_ms, 0.0);
  }
}

TEST_P(DatTest, LosesAnOccludedTargetAndDetectsItWhereItReappears) {
  if (GetParam() == "struck") {
    // Struck has no loss signal of its own (its score stays high on the background, which here has
    // the target's statistics) and moves off the flat occluder onto texture that PHOG accepts.
    GTEST_SKIP() << "struck gives DAT no loss cue on this scene";
  }
  TargetTracker dat(config_with(GetParam()));
  ASSERT_TRUE(dat.start(scene_.frame({100, 80}), Scene::box({100, 80})).is_ok());
  ASSERT_TRUE(dat.process(scene_.frame({103, 82})).has_target());
  // Occluded: the PHOG of a flat box is far from the model's; the detector finds nothing.
  bool lost = false;
  for (int k = 0; k < 3; ++k) {
    const TrackFrame r = dat.process(scene_.occluded({103, 82}));
    lost = lost || r.mode == TrackMode::lost;
    if (r.mode == TrackMode::lost) {
      EXPECT_TRUE(r.detection_ran);
      EXPECT_FALSE(r.note.empty());
    }
  }
  EXPECT_TRUE(lost);
  // It reappears far away: found by the detector, corners from the homography.
  const cv::Point there{280, 200};
  const TrackFrame found = dat.process(scene_.frame(there));
  ASSERT_EQ(found.mode, TrackMode::detect) << found.note;
  EXPECT_LT(mean_corner_distance(found.corners, box_corners(Scene::box(there))), 2.0);
  EXPECT_GE(found.inliers, dat.config().detector.min_inliers);
  EXPECT_GE(found.matches, found.inliers / 2);
  // And is tracked from there.
  const TrackFrame next = dat.process(scene_.frame(there + cv::Point{2, 1}));
  EXPECT_EQ(next.mode, TrackMode::track) << next.note;
  EXPECT_GT(iou(next.box, Scene::box(there + cv::Point{2, 1})), 0.6);
}

INSTANTIATE_TEST_SUITE_P(AllTrackers, DatTest, ::testing::ValuesIn(tracker_names()),
                         [](const ::testing::TestParamInfo<std::string>& param_info) {
                           std::string name = param_info.param;
                           for (char& c : name) c = std::isalnum(static_cast<unsigned char>(c)) ? c : '_';
                           return name;
                         });

// The target turning in the image plane by 1.5 degrees a frame for 60 degrees (the AUV yawing over
// it). With our KCF's rotation filter every frame is tracked, the corners turn with the target and
// its PHOG, taken from the target seen upright, stays close to the model's (taken from the upright
// box, it does not: tested by hand). Without it the tracked box stays upright, and its PHOG loses
// the target.
TEST(Dat, WithTheRotationFilterTheCornersTurnWithTheTarget) {
  const cv::Mat background = testing::textured_image({480, 360}, 53);
  // A target of mostly horizontal edges (bars over a texture): its PHOG changes when it turns.
  cv::Mat target = testing::textured_image({120, 90}, 54, 40);
  for (int y = 6; y < 90; y += 14) cv::rectangle(target, cv::Rect{4, y, 112, 6}, cv::Scalar(30, 40, 200), cv::FILLED);
  const double step = 1.5 * CV_PI / 180.0;
  const cv::Point2d centre{240.0, 180.0};
  const auto frame = [&](int k) { return testing::paste_turned(background, target, centre, k * step); };
  const auto truth = [&](int k) { return box_corners(OrientedBox{centre, {120.0, 90.0}, k * step}); };
  for (const bool rotation : {true, false}) {
    TargetTrackerConfig config = config_with("kcf");
    config.trackers.kcf.rotation.enabled = rotation;
    // Every turn taken, as the servo's configurations have it. (With DAT's default, small turns
    // taken in part, the corners lag by up to 10 px over the first frames, and the PHOG of the
    // barred target loses some of them.)
    config.trackers.kcf.rotation.small_turn_deg = 0.0;
    config.redetect_interval_frames = 0;  // the tracked corners only
    TargetTracker dat(config);
    ASSERT_TRUE(dat.start(frame(0), {180.0, 135.0, 120.0, 90.0}).is_ok());
    double worst = 0.0, last = 0.0;
    int tracked = 0;
    for (int k = 1; k <= 40; ++k) {
      const TrackFrame r = dat.process(frame(k));
      tracked += r.mode == TrackMode::track ? 1 : 0;
      last = mean_corner_distance(r.corners, truth(k));
      worst = std::max(worst, last);
      if (rotation && r.mode == TrackMode::track) {
        EXPECT_TRUE(is_convex_clockwise(r.corners)) << k;
        EXPECT_LT(r.phog_distance, config.phog_loss_threshold) << k;
      }
    }
    if (rotation) {
      EXPECT_EQ(tracked, 40);
      EXPECT_LT(worst, 6.0);
    } else {
      // The upright box's PHOG drifts from the model's as the target turns: frames are lost and the
      // detector (the target has SIFT keypoints) has to find it again.
      EXPECT_LT(tracked, 40);
    }
  }
}

// The same barred target turning on past half a turn (1.5 degrees a frame for 130 frames, to 195):
// the angle wraps, so every frame is tracked and the corners follow. (With the angle bounded at
// 180 degrees they ended 15 degrees behind.) The PHOG is taken from the target seen upright all
// the way, also where the turned box's sides are parallel to an upright box's again.
TEST(Dat, ATargetTurningOverIsTrackedThroughHalfATurn) {
  const cv::Mat background = testing::textured_image({480, 360}, 53);
  cv::Mat target = testing::textured_image({120, 90}, 54, 40);
  for (int y = 6; y < 90; y += 14) cv::rectangle(target, cv::Rect{4, y, 112, 6}, cv::Scalar(30, 40, 200), cv::FILLED);
  cv::rectangle(target, cv::Rect{4, 4, 30, 30}, cv::Scalar(20, 200, 20), cv::FILLED);  // not symmetric under a half turn
  const double step = 1.5 * CV_PI / 180.0;
  const cv::Point2d centre{240.0, 180.0};
  const auto frame = [&](int k) { return testing::paste_turned(background, target, centre, k * step); };
  TargetTrackerConfig config = config_with("kcf");
  config.trackers.kcf.rotation.small_turn_deg = 0.0;
  config.redetect_interval_frames = 0;
  TargetTracker dat(config);
  ASSERT_TRUE(dat.start(frame(0), {180.0, 135.0, 120.0, 90.0}).is_ok());
  for (int k = 1; k <= 130; ++k) {
    const TrackFrame r = dat.process(frame(k));
    ASSERT_EQ(r.mode, TrackMode::track) << k << ": " << r.note;
    EXPECT_LT(mean_corner_distance(r.corners, box_corners(OrientedBox{centre, {120.0, 90.0}, k * step})), 12.0) << k;  // 9.2 px at most
  }
}

// A thin target going away (Crossing's pedestrian in a frame of half size: 8.5 px wide at first,
// 7 px later) and turning slowly. With the rotation filter its PHOG is taken from the target seen
// upright, which must work below 8 px a side as the upright box's does. (It did not: to_gray8
// refused the patch once the box was 7 px wide, and the target was lost on every frame after.)
// While the turn is a fraction of a degree, its PHOG distances are those of the upright box's.
TEST(Dat, AThinTurningTargetIsTrackedWithTheRotationFilterBelow8Pixels) {
  const cv::Mat background = testing::textured_image({240, 180}, 57);
  cv::Mat figure(60, 20, CV_8UC3, cv::Scalar(40, 60, 200));
  cv::rectangle(figure, cv::Rect{3, 6, 14, 16}, cv::Scalar(220, 220, 230), cv::FILLED);
  cv::rectangle(figure, cv::Rect{6, 36, 8, 20}, cv::Scalar(20, 20, 20), cv::FILLED);
  const double step = 0.2 * CV_PI / 180.0;
  const cv::Point2d centre{120.0, 90.0};
  constexpr int kFrames = 30;
  const auto width = [](int k) { return 10.0 - 5.0 * k / kFrames; };  // 10 -> 5 px, 3:1
  const auto frame = [&](int k) {
    cv::Mat small;
    cv::resize(figure, small, cv::Size{int(std::lround(width(k))), int(std::lround(3.0 * width(k)))}, 0, 0, cv::INTER_AREA);
    return testing::paste_turned(background, small, centre, k * step);
  };
  std::vector<float> upright_distances;
  for (const bool rotation : {false, true}) {
    TargetTrackerConfig config = config_with("bacf");
    config.trackers.bacf.rotation.enabled = rotation;
    config.trackers.bacf.rotation.small_turn_deg = 0.0;  // the turn as estimated: a patch is resampled
    config.redetect_interval_frames = 0;
    TargetTracker dat(config);
    ASSERT_TRUE(dat.start(frame(0), {115.0, 75.0, 10.0, 30.0}).is_ok());
    double narrowest = 1e9;
    for (int k = 1; k <= kFrames; ++k) {
      const TrackFrame r = dat.process(frame(k));
      ASSERT_TRUE(r.has_target()) << rotation << " " << k << ": " << r.note;
      EXPECT_LT(std::hypot(r.box.x + 0.5 * r.box.width - centre.x, r.box.y + 0.5 * r.box.height - centre.y), 2.0) << k;
      narrowest = std::min(narrowest, r.box.width);
      if (!rotation) {
        upright_distances.push_back(r.phog_distance);
      } else if (k <= 3) {
        EXPECT_NEAR(r.phog_distance, upright_distances[std::size_t(k - 1)], 0.05) << k;
      }
    }
    EXPECT_LT(narrowest, 7.5) << rotation;  // the case: a box below 8 px
  }
}

// A target the detector finds turned by 30 degrees (after it was covered): with the rotation
// filter the tracker starts turned as the homography's corners are, so the tracked corners go on
// from them instead of jumping to their upright box.
TEST(Dat, ATurnedTargetFoundByTheDetectorIsTrackedTurned) {
  const cv::Mat background = testing::textured_image({480, 360}, 55);
  const cv::Mat target = testing::textured_image({160, 120}, 56, 160);
  const double turn = 30.0 * CV_PI / 180.0;
  const cv::Point2d there{300.0, 200.0};
  const Quad truth = box_corners(OrientedBox{there, {160.0, 120.0}, turn});
  TargetTrackerConfig config = config_with("kcf");
  config.trackers.kcf.rotation.enabled = true;
  TargetTracker dat(config);
  ASSERT_TRUE(dat.start(testing::paste(background, target, {60, 60}), {60.0, 60.0, 160.0, 120.0}).is_ok());
  ASSERT_EQ(dat.process(testing::paste(background, target, {62, 61})).mode, TrackMode::track);
  // A flat cover where it was, until the target is lost.
  cv::Mat covered = background.clone();
  cv::rectangle(covered, cv::Rect{50, 50, 180, 140}, cv::Scalar(128, 128, 128), cv::FILLED);
  int gone = 0;
  while (gone < 10 && dat.process(covered).has_target()) ++gone;
  ASSERT_LT(gone, 10) << "the covered target was never lost";
  const TrackFrame found = dat.process(testing::paste_turned(background, target, there, turn));
  ASSERT_EQ(found.mode, TrackMode::detect) << found.note;
  EXPECT_LT(mean_corner_distance(found.corners, truth), 3.0);
  for (int k = 0; k < 5; ++k) {
    const TrackFrame r = dat.process(testing::paste_turned(background, target, there, turn));
    ASSERT_EQ(r.mode, TrackMode::track) << k << ": " << r.note;
    EXPECT_LT(mean_corner_distance(r.corners, truth), 4.0) << k;  // started on their upright box: 70 px off
  }
}

TEST(Dat, PeriodicRedetectionRunsAfterTheFramesResult) {
  const Scene scene;
  TargetTrackerConfig c;
  c.redetect_interval_frames = 3;
  TargetTracker dat(c);
  ASSERT_TRUE(dat.start(scene.frame({100, 80}), Scene::box({100, 80})).is_ok());
  // The due frame's result is the tracker's (no detection on its path); finish_frame() then runs
  // the re-detection on that frame and restarts the tracker at the detected box.
  for (int k = 1; k <= 2; ++k) {
    const TrackFrame r = dat.process(scene.frame({100 + k, 80}));
    EXPECT_EQ(r.mode, TrackMode::track);
    EXPECT_FALSE(r.detection_ran);
    const FrameFollowUp after = dat.finish_frame();
    EXPECT_TRUE(after.learned);
    EXPECT_FALSE(after.detection_ran);
  }
  const TrackFrame due = dat.process(scene.frame({103, 80}));
  EXPECT_EQ(due.mode, TrackMode::track);
  EXPECT_FALSE(due.detection_ran);
  EXPECT_TRUE(dat.frame_pending());
  const FrameFollowUp after = dat.finish_frame();
  EXPECT_TRUE(after.detection_ran);
  EXPECT_TRUE(after.corrected) << after.note;
  EXPECT_GT(after.inliers, 0);
  EXPECT_FALSE(dat.frame_pending());
  EXPECT_FALSE(dat.finish_frame().detection_ran);  // nothing left to do
  EXPECT_EQ(dat.process(scene.frame({104, 80})).mode, TrackMode::track);
}

TEST(Dat, AHandedOutRedetectionRunsOnAnotherThreadAndGivesTheInlineResult) {
  const Scene scene;
  TargetTrackerConfig inline_config;
  inline_config.redetect_interval_frames = 3;
  TargetTrackerConfig handed_config = inline_config;
  handed_config.hand_out_redetections = true;
  TargetTracker inline_dat(inline_config), handed_dat(handed_config);
  ASSERT_TRUE(inline_dat.start(scene.frame({100, 80}), Scene::box({100, 80})).is_ok());
  ASSERT_TRUE(handed_dat.start(scene.frame({100, 80}), Scene::box({100, 80})).is_ok());
  int jobs = 0;
  for (int k = 1; k <= 7; ++k) {
    const cv::Mat frame = scene.frame({100 + k, 80});
    const TrackFrame a = inline_dat.process(frame);
    const TrackFrame b = handed_dat.process(frame);
    EXPECT_EQ(a.mode, b.mode) << k;
    EXPECT_DOUBLE_EQ(a.box.x, b.box.x) << k;
    EXPECT_DOUBLE_EQ(a.box.y, b.box.y) << k;
    const FrameFollowUp inline_after = inline_dat.finish_frame();
    const FrameFollowUp handed_after = handed_dat.finish_frame();
    EXPECT_FALSE(handed_after.detection_ran);  // not run by finish_frame
    std::optional<RedetectionJob> job = handed_dat.take_redetection();
    ASSERT_EQ(job.has_value(), inline_after.detection_ran) << k;
    if (!job) continue;
    ++jobs;
    EXPECT_FALSE(handed_dat.take_redetection().has_value());  // handed out once
    Result<DetectionResult> detection = Result<DetectionResult>::error("not run");
    std::thread worker([&] { detection = job->run(); });
    worker.join();
    const FrameFollowUp applied = handed_dat.finish_redetection(*job, detection);
    EXPECT_TRUE(applied.detection_ran);
    EXPECT_EQ(applied.corrected, inline_after.corrected) << applied.note;
    EXPECT_EQ(applied.inliers, inline_after.inliers);
  }
  EXPECT_EQ(jobs, 2);  // frames 3 and 6
}

TEST(Dat, AHandedOutRedetectionOfAReplacedModelIsDropped) {
  const Scene scene;
  TargetTrackerConfig c;
  c.redetect_interval_frames = 2;
  c.hand_out_redetections = true;
  TargetTracker dat(c);
  ASSERT_TRUE(dat.start(scene.frame({100, 80}), Scene::box({100, 80})).is_ok());
  // Tracks frames first..last (the target moving right) until a re-detection is handed out.
  const auto track_until_job = [&](int first, int last) {
    std::optional<RedetectionJob> job;
    for (int k = first; k <= last && !job; ++k) {
      EXPECT_EQ(dat.process(scene.frame({100 + k, 80})).mode, TrackMode::track);
      dat.finish_frame();
      job = dat.take_redetection();
    }
    return job;
  };
  const std::optional<RedetectionJob> job = track_until_job(1, 2);
  ASSERT_TRUE(job.has_value());
  // The appearance is refreshed while the job runs: its detector is the old model's, kept alive by
  // the job; its result no longer applies.
  ASSERT_TRUE(dat.update_model(scene.frame({102, 80}), Scene::box({102, 80})).is_ok());
  const Result<DetectionResult> detection = job->run();
  ASSERT_TRUE(detection.is_ok());
  const FrameFollowUp dropped = dat.finish_redetection(*job, detection);
  EXPECT_FALSE(dropped.detection_ran);
  EXPECT_FALSE(dropped.corrected);
  EXPECT_NE(dropped.note.find("dropped"), std::string::npos) << dropped.note;
  // The next due re-detection is handed out again, on the new model.
  const std::optional<RedetectionJob> next = track_until_job(3, 6);
  ASSERT_TRUE(next.has_value());
  const FrameFollowUp applied = dat.finish_redetection(*next, next->run());
  EXPECT_TRUE(applied.detection_ran) << applied.note;
}

TEST(Dat, WithoutFinishFrameTheNextFrameFinishesThePreviousOne) {
  const Scene scene;
  TargetTrackerConfig c;
  c.redetect_interval_frames = 3;
  TargetTracker dat(c);
  ASSERT_TRUE(dat.start(scene.frame({100, 80}), Scene::box({100, 80})).is_ok());
  std::vector<bool> detections;
  for (int k = 1; k <= 7; ++k) {
    const TrackFrame r = dat.process(scene.frame({100 + k, 80}));
    EXPECT_EQ(r.mode, TrackMode::track) << k << ": " << r.note;
    detections.push_back(r.detection_ran);
  }
  // Due on frames 3 and 6, run when frames 4 and 7 come.
  EXPECT_EQ(detections, (std::vector<bool>{false, false, false, true, false, false, true}));
}

TEST(Dat, SplitAndWholeStepsGiveTheSameTrack) {
  const Scene scene;
  TargetTracker split, whole;
  ASSERT_TRUE(split.start(scene.frame({100, 80}), Scene::box({100, 80})).is_ok());
  ASSERT_TRUE(whole.start(scene.frame({100, 80}), Scene::box({100, 80})).is_ok());
  for (int k = 1; k <= 10; ++k) {
    const cv::Mat frame = scene.frame({100 + 2 * k, 80 + k});
    const TrackFrame a = split.process(frame);
    split.finish_frame();
    const TrackFrame b = whole.process(frame);
    EXPECT_EQ(a.mode, b.mode);
    EXPECT_DOUBLE_EQ(a.box.x, b.box.x) << k;
    EXPECT_DOUBLE_EQ(a.box.y, b.box.y) << k;
    EXPECT_DOUBLE_EQ(a.box.width, b.box.width) << k;
  }
}

TEST(Dat, FrameSizeChangeSearchesAgainAtTheNewSize) {
  const Scene scene;
  TargetTracker dat;
  ASSERT_TRUE(dat.start(scene.frame({100, 80}), Scene::box({100, 80})).is_ok());
  cv::Mat bigger;
  cv::resize(scene.frame({100, 80}), bigger, {}, 1.25, 1.25, cv::INTER_LINEAR);
  const TrackFrame r = dat.process(bigger);
  EXPECT_NE(r.note.find("size changed"), std::string::npos) << r.note;
  ASSERT_EQ(r.mode, TrackMode::detect) << r.note;
  EXPECT_EQ(r.image_size, bigger.size());
  EXPECT_LT(mean_corner_distance(r.corners, box_corners({125, 100, 200, 150})), 3.0);
  EXPECT_EQ(dat.process(bigger).mode, TrackMode::track);
}

TEST(Dat, BadFramesAreReportedAndTheStateMachineKeepsGoing) {
  const Scene scene;
  TargetTracker dat;
  const TrackFrame before_start = dat.process(scene.frame({100, 80}));
  EXPECT_EQ(before_start.mode, TrackMode::lost);
  EXPECT_NE(before_start.note.find("start()"), std::string::npos);

  ASSERT_TRUE(dat.start(scene.frame({100, 80}), Scene::box({100, 80})).is_ok());
  for (const cv::Mat& bad : {cv::Mat{}, cv::Mat(1, 1, CV_8UC1), cv::Mat(100, 100, CV_64FC1)}) {
    const TrackFrame r = dat.process(bad);
    EXPECT_EQ(r.mode, TrackMode::lost);
    EXPECT_NE(r.note.find("unusable frame"), std::string::npos) << r.note;
  }
  EXPECT_TRUE(dat.tracking());
  cv::Mat gray, gray16;
  cv::cvtColor(scene.frame({102, 81}), gray, cv::COLOR_BGR2GRAY);
  gray.convertTo(gray16, CV_16U, 256.0);
  const TrackFrame r16 = dat.process(gray16);
  EXPECT_EQ(r16.mode, TrackMode::track) << r16.note;
  EXPECT_GT(iou(r16.box, Scene::box({102, 81})), 0.6);
}

TEST(Dat, StartRefusesBadRoisAndKeepsTheCurrentTarget) {
  const Scene scene;
  TargetTracker dat;
  EXPECT_FALSE(dat.start(scene.frame({100, 80}), {600, 500, 50, 50}).is_ok());
  EXPECT_FALSE(dat.started());
  ASSERT_TRUE(dat.start(scene.frame({100, 80}), Scene::box({100, 80})).is_ok());
  const int keypoints = dat.model_quality().keypoints;
  EXPECT_NE(dat.start(scene.frame({100, 80}), {10, 10, 3, 3}).error().find("smaller"), std::string::npos);
  EXPECT_FALSE(dat.start(cv::Mat{}, Scene::box({100, 80})).is_ok());
  EXPECT_TRUE(dat.started());
  EXPECT_EQ(dat.model_quality().keypoints, keypoints);
  EXPECT_EQ(dat.process(scene.frame({101, 80})).mode, TrackMode::track);
  // Partly outside: clipped to the frame.
  const Result<TrackFrame> clipped = dat.start(scene.frame({100, 80}), {400, 300, 200, 200});
  ASSERT_TRUE(clipped.is_ok()) << clipped.error();
  EXPECT_EQ(clipped.value().box, (cv::Rect2d{400, 300, 80, 60}));
}

TEST(Dat, TexturelessRoiIsTrackedButReported) {
  cv::Mat frame = Scene{}.frame({100, 80});
  cv::rectangle(frame, cv::Rect{300, 200, 60, 60}, cv::Scalar(30, 30, 30), cv::FILLED);
  cv::rectangle(frame, cv::Rect{315, 215, 30, 30}, cv::Scalar(220, 220, 220), cv::FILLED);
  TargetTracker dat;
  const Result<TrackFrame> first = dat.start(frame, {300, 200, 60, 60});
  ASSERT_TRUE(first.is_ok()) << first.error();
  EXPECT_FALSE(dat.model_quality().textured);
  EXPECT_NE(first.value().note.find("textureless"), std::string::npos);
  const TrackFrame r = dat.process(frame);
  EXPECT_EQ(r.mode, TrackMode::track) << r.note;
}

// A small target (8x26 px, like a far pedestrian), seen with sub-pixel shifts and sensor noise:
// its PHOG on a 4x4 grid has cells of 2x6 px, whose histograms are noise that declares correct
// frames lost; the check keeps to the levels with cells of phog_min_cell_px.
cv::Mat small_target_frame(const cv::Mat& background, const cv::Mat& patch, int k) {
  // Shifted by a fraction of a pixel and squeezed or stretched by up to 15 % (a walking figure).
  const double sx = 1.0 + 0.15 * std::sin(0.9 * k);
  const cv::Mat shift = (cv::Mat_<double>(2, 3) << sx, 0, 0.37 * (k % 3) + 4.0 * (1.0 - sx), 0, 1, 0.29 * (k % 4));
  cv::Mat moved;
  cv::warpAffine(patch, moved, shift, patch.size(), cv::INTER_LINEAR, cv::BORDER_REFLECT);
  cv::Mat frame = testing::paste(background, moved, {100 + k, 100 + k / 2});
  cv::Mat noise(frame.size(), CV_16SC3);
  cv::RNG rng(std::uint64_t(1000 + k));
  rng.fill(noise, cv::RNG::NORMAL, 0, 8);
  frame.convertTo(frame, CV_16SC3);
  frame += noise;
  frame.convertTo(frame, CV_8UC3);
  return frame;
}

int tracked_frames_of_a_small_target(double phog_min_cell_px) {
  const cv::Mat background = testing::textured_image({320, 240}, 51);
  cv::Mat patch = testing::textured_image({8, 26}, 52, 8);
  // Low contrast, as a figure far away. (At 0.5 the tracker, since it enlarges small targets to a
  // 64 px template, holds the box well enough that every level loses only 3 frames; at 0.4, 17.)
  patch.convertTo(patch, CV_8UC3, 0.4, 60);
  TargetTrackerConfig c;
  c.phog_min_cell_px = phog_min_cell_px;
  // Upright: the box's own PHOG, whose levels this measures. (With the rotation filter the tracker
  // holds the box well enough that every level loses no frame either.)
  c.trackers.bacf.rotation.enabled = false;
  // The rescaled boxes are two more draws of a noisy distance, and keep some of every level's
  // false alarms (38 frames tracked instead of 35 or fewer): off, to measure the levels alone.
  c.phog_rescale_factor = 1.0;
  TargetTracker dat(c);
  if (!dat.start(small_target_frame(background, patch, 0), {100, 100, 8, 26}).is_ok()) return -1;
  int tracked = 0;
  for (int k = 1; k <= 40; ++k) {
    const TrackFrame r = dat.process(small_target_frame(background, patch, k));
    if (r.mode == TrackMode::track && iou(r.box, {100.0 + k, 100.0 + k / 2, 8, 26}) > 0.4) ++tracked;
  }
  return tracked;
}

TEST(Dat, ASmallTargetIsCheckedOnThePyramidLevelsItsSizeCarries) {
  const int coarse = tracked_frames_of_a_small_target(8.0), every_level = tracked_frames_of_a_small_target(0.0);
  EXPECT_GE(coarse, 25) << "every level: " << every_level;
  EXPECT_GE(coarse, every_level + 5);
}

TEST(Dat, TheModelKeepsItsPhogAtEveryLevelCount) {
  const Scene scene;
  const Result<TargetModel> m = build_target_model(scene.frame({100, 80}), Scene::box({100, 80}), TargetModelConfig{});
  ASSERT_TRUE(m.is_ok()) << m.error();
  const PhogConfig phog;
  ASSERT_EQ(m.value().phog_by_levels.size(), std::size_t(phog.levels + 1));
  for (int l = 0; l <= phog.levels; ++l) {
    PhogConfig fewer = phog;
    fewer.levels = l;
    EXPECT_EQ(m.value().phog_by_levels[std::size_t(l)].histogram.size(), phog_length(fewer));
  }
  EXPECT_EQ(m.value().phog_by_levels.back().histogram, m.value().phog.histogram);
}

TEST(Dat, UpdateModelReplacesTheModelButNotWithATexturelessOne) {
  const Scene scene;
  TargetTracker dat;
  EXPECT_FALSE(dat.update_model(scene.frame({100, 80}), Scene::box({100, 80})).is_ok());
  ASSERT_TRUE(dat.start(scene.frame({100, 80}), Scene::box({100, 80})).is_ok());
  ASSERT_TRUE(dat.update_model(scene.frame({110, 85}), Scene::box({110, 85})).is_ok());
  EXPECT_EQ(dat.model()->roi, Scene::box({110, 85}));
  const cv::Mat flat(360, 480, CV_8UC3, cv::Scalar(90, 90, 90));
  EXPECT_NE(dat.update_model(flat, Scene::box({110, 85})).message().find("textureless"), std::string::npos);
  EXPECT_EQ(dat.model()->roi, Scene::box({110, 85}));
  dat.reset();
  EXPECT_FALSE(dat.started());
}

TEST(Dat, ValidateNamesTheKey) {
  auto message = [](const TargetTrackerConfig& c) {
    try {
      c.validate();
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string{};
  };
  TargetTrackerConfig c;
  c.tracker = "meanshift";
  EXPECT_NE(message(c).find("dat.tracker"), std::string::npos) << message(c);
  EXPECT_THROW(TargetTracker{c}, std::invalid_argument);
  c = TargetTrackerConfig{};
  c.phog_loss_threshold = 0;
  EXPECT_NE(message(c).find("dat.phog_loss_threshold"), std::string::npos);
  c = TargetTrackerConfig{};
  c.phog_rescale_factor = 0.9;  // a factor below 1 would be the same pair of sizes, inverted
  EXPECT_NE(message(c).find("dat.phog_rescale_factor"), std::string::npos);
  c = TargetTrackerConfig{};
  c.hold_frames = -1;
  EXPECT_NE(message(c).find("dat.hold_frames"), std::string::npos);
  c = TargetTrackerConfig{};
  c.colour_min_ratio = 1.5;
  EXPECT_NE(message(c).find("dat.colour_min_ratio"), std::string::npos);
  c = TargetTrackerConfig{};
  c.detector.min_inliers = 2;
  EXPECT_NE(message(c).find("dat.detector.min_inliers"), std::string::npos);
  c = TargetTrackerConfig{};
  c.model.min_keypoints = c.detector.min_inliers - 1;  // such a model could never be detected
  EXPECT_NE(message(c).find("dat.model.min_keypoints"), std::string::npos);
  c = TargetTrackerConfig{};
  c.psr_loss_threshold = -1.0;
  EXPECT_NE(message(c).find("dat.psr_loss_threshold"), std::string::npos);
  c = TargetTrackerConfig{};
  c.confidence_drop_ratio = 1.0;
  EXPECT_NE(message(c).find("dat.confidence_drop_ratio"), std::string::npos);
  c = TargetTrackerConfig{};
  c.trackers.kcf.interp_factor = 0.0;
  EXPECT_NE(message(c).find("dat.trackers.kcf.interp_factor"), std::string::npos);
  c = TargetTrackerConfig{};
  c.model.phog.bins = 1000;
  EXPECT_NE(message(c).find("dat.model.phog.bins"), std::string::npos);
  EXPECT_EQ(message(TargetTrackerConfig{}), "");
}

TEST(Dat, TheTrackersPsrIsASecondLossCue) {
  const Scene scene;
  // A PSR threshold no frame reaches: every tracked frame of our KCF is lost on the PSR cue (and,
  // the target being textured, re-detected).
  TargetTrackerConfig strict;
  strict.tracker = "kcf";
  strict.psr_loss_threshold = 1e6;
  TargetTracker dat(strict);
  ASSERT_TRUE(dat.start(scene.frame({100, 80}), Scene::box({100, 80})).is_ok());
  const TrackFrame r = dat.process(scene.frame({103, 82}));
  EXPECT_TRUE(std::isfinite(r.tracker_psr));
  EXPECT_NE(r.note.find("PSR"), std::string::npos) << r.note;
  EXPECT_TRUE(r.detection_ran);
  // With the default threshold a well-tracked frame passes, and a tracker without a PSR (NaN) is
  // never lost on it.
  TargetTracker normal(config_with("kcf"));
  ASSERT_TRUE(normal.start(scene.frame({100, 80}), Scene::box({100, 80})).is_ok());
  const TrackFrame ok = normal.process(scene.frame({103, 82}));
  EXPECT_EQ(ok.mode, TrackMode::track) << ok.note;
  EXPECT_GT(ok.tracker_psr, normal.config().psr_loss_threshold);
  TargetTrackerConfig without_psr = strict;
  without_psr.tracker = "opencv-kcf";
  TargetTracker no_psr(without_psr);
  ASSERT_TRUE(no_psr.start(scene.frame({100, 80}), Scene::box({100, 80})).is_ok());
  const TrackFrame nan_psr = no_psr.process(scene.frame({103, 82}));
  EXPECT_EQ(nan_psr.mode, TrackMode::track) << nan_psr.note;
  EXPECT_TRUE(std::isnan(nan_psr.tracker_psr));
}

TEST(Dat, ATargetHalfOutOfViewIsKeptAndOneThatLeftTheViewIsLost) {
  // The target slides out to the left, 8 px a frame; the truth is the part of it in view.
  const Scene scene;
  const auto visible = [](cv::Point at) { return Scene::box(at) & cv::Rect2d(0, 0, 480, 360); };
  TargetTracker dat(config_with("bacf"));  // a tracker with a PSR and a confidence
  ASSERT_TRUE(dat.start(scene.frame({100, 80}), Scene::box({100, 80})).is_ok());
  int at_border = 0;
  for (int k = 1; k <= 40; ++k) {
    const cv::Point at{100 - 8 * k, 80};
    const TrackFrame r = dat.process(scene.frame(at));
    const double in_view = visible(at).area() / Scene::box(at).area();
    if (in_view >= 0.5) {
      // Its box at the border, vouched for by the tracker's peak: still tracked, not searched for.
      ASSERT_EQ(r.mode, TrackMode::track) << "frame " << k << ": " << r.note;
      EXPECT_GT(iou(r.box, visible(at)), 0.9) << "frame " << k;
      if (r.box.x <= 0.0) ++at_border;
    } else if (in_view == 0.0) {
      EXPECT_EQ(r.mode, TrackMode::lost) << "frame " << k << " (out of view): " << r.note;  // no false track
    }
  }
  EXPECT_GE(at_border, 5);
  // A textureless target, which the detector cannot find again: the tracker's cues are used at
  // the border all the same, and only there.
  const cv::Mat background = testing::textured_image({480, 360}, 51);
  cv::Mat plain(60, 60, CV_8UC3, cv::Scalar(30, 30, 30));
  plain(cv::Rect(15, 15, 30, 30)).setTo(cv::Scalar(220, 220, 220));
  TargetTracker flat(config_with("bacf"));
  ASSERT_TRUE(flat.start(testing::paste(background, plain, {60, 150}), {60, 150, 60, 60}).is_ok());
  ASSERT_FALSE(flat.model_quality().textured);
  for (int k = 1; k <= 26; ++k) {
    const cv::Point at{60 - 5 * k, 150};
    const TrackFrame f = flat.process(testing::paste(background, plain, at));
    const cv::Rect2d in_view = cv::Rect2d(at.x, at.y, 60, 60) & cv::Rect2d(0, 0, 480, 360);
    if (in_view.width >= 30) {
      ASSERT_EQ(f.mode, TrackMode::track) << "frame " << k << ": " << f.note;
      EXPECT_GT(iou(f.box, in_view), 0.8) << "frame " << k;
    } else if (in_view.width <= 0) {
      EXPECT_EQ(f.mode, TrackMode::lost) << "frame " << k << " (out of view): " << f.note;
    }
  }
  // A tracker without a PSR gives nothing to trust a box at the border with: lost there, as before.
  TargetTracker no_psr(config_with("opencv-csrt"));
  ASSERT_TRUE(no_psr.start(scene.frame({100, 80}), Scene::box({100, 80})).is_ok());
  TrackFrame r;
  for (int k = 1; k <= 16 && r.note.find("border") == std::string::npos; ++k) r = no_psr.process(scene.frame({100 - 8 * k, 80}));
  EXPECT_NE(r.note.find("the box reaches the image border (and the tracker gives no PSR"), std::string::npos) << r.note;
  // And lose_at_border = false never looks at the border.
  TargetTrackerConfig keep = config_with("opencv-csrt");
  keep.lose_at_border = false;
  TargetTracker kept(keep);
  ASSERT_TRUE(kept.start(scene.frame({100, 80}), Scene::box({100, 80})).is_ok());
  for (int k = 1; k <= 20; ++k) {
    const TrackFrame f = kept.process(scene.frame({100 - 8 * k, 80}));
    EXPECT_EQ(f.note.find("border"), std::string::npos) << "frame " << k << ": " << f.note;
  }
}

// The PHOG check of a box whose scale lags the target's: the target grows to 1.4x its first size
// over 24 frames about a fixed centre, then keeps it, and the tracker's scale filter cannot follow
// (a single scale). PHOG threshold 0.05: the lagging box's distance passes it at frame 11 (0.052),
// the right-sized box's is 0.01-0.02. With phog_rescale_factor 1.15 the box is rescaled twice
// (frames 11 and 21) and the target stays tracked, ending at IoU 0.89; without, frame 11 is lost
// and the target re-detected, and the box then lags again (IoU 0.71 at the end).
TEST(Dat, APhogFalseAlarmOfALaggingScaleIsUndoneByTheTrackersSize) {
  const cv::Mat background = testing::textured_image({480, 360}, 51), texture = testing::textured_image({320, 240}, 52, 160);
  const cv::Point2d centre{240, 180};
  const auto truth = [&](int k) {
    const double g = 1.0 + 0.4 * std::min(k, 24) / 24.0;
    return cv::Rect2d{std::round(centre.x - 80 * g), std::round(centre.y - 60 * g), std::round(160 * g), std::round(120 * g)};
  };
  const auto frame = [&](int k) {
    const cv::Rect2d t = truth(k);
    cv::Mat patch;
    cv::resize(texture, patch, cv::Size(int(t.width), int(t.height)), 0, 0, cv::INTER_AREA);
    return testing::paste(background, patch, cv::Point(int(t.x), int(t.y)));
  };
  struct Outcome {
    int searched = 0, rescaled = 0;
    double last_iou = 0.0;
  };
  const auto run = [&](double factor) {
    TargetTrackerConfig c = config_with("bacf");
    c.trackers.bacf.scale.number_of_scales = 1;
    c.trackers.bacf.scale.sampled_scales = 1;
    c.trackers.bacf.color_scale.enabled = false;
    c.redetect_interval_frames = 0;
    c.phog_loss_threshold = 0.05;
    c.phog_rescale_factor = factor;
    TargetTracker dat(c);
    EXPECT_TRUE(dat.start(frame(0), truth(0)).is_ok());
    Outcome o;
    for (int k = 1; k <= 34; ++k) {
      const TrackFrame r = dat.process(frame(k));
      o.searched += r.mode != TrackMode::track;
      o.rescaled += r.note.find("rescaled") != std::string::npos;
      o.last_iou = r.has_target() ? iou(r.box, truth(k)) : 0.0;
    }
    return o;
  };
  const Outcome rescaled = run(1.15), plain = run(1.0);
  EXPECT_EQ(rescaled.searched, 0);
  EXPECT_GE(rescaled.rescaled, 1);
  EXPECT_GT(rescaled.last_iou, 0.85);
  EXPECT_GE(plain.searched, 1);  // lost on the PHOG distance, found again by the detector
  EXPECT_EQ(plain.rescaled, 0);
  EXPECT_GT(rescaled.last_iou, plain.last_iou + 0.1);
}

// A target covered for 6 frames by something else that moves with it (the evaluator's `occlude`
// copy), with no detector to find it again (a textureless model, as both development sequences'
// are). The tracker's confidence drops on the cover; it holds its box, coasting, instead of
// following and learning the cover: mean IoU 0.91 over the covered frames, against 0.63 when it
// follows the cover. Both are on the target after the cover here (least IoU 0.98 and 0.97); on the
// evaluator's copies the learnt cover costs frames after it too (docs/vision.md).
struct CoverRun {
  int held = 0;               // frames in mode hold, each with the hold's note (-1: a hold without it)
  double covered_iou = 0.0;   // mean over the covered frames
  double after_iou = 1.0;     // the least over the 10 frames after
};
CoverRun track_through_a_cover(int hold_frames) {
  const cv::Mat background = testing::textured_image({480, 360}, 51);
  const cv::Mat target = testing::textured_image({160, 120}, 52, 160);
  const cv::Mat cover = testing::textured_image({184, 144}, 53, 40);
  const auto at = [](int k) { return cv::Point{100 + 3 * k, 80 + 2 * k}; };
  TargetTrackerConfig c;
  c.model.min_keypoints = 100000;  // no detector
  c.hold_frames = hold_frames;
  TargetTracker dat(c);
  CoverRun run;
  if (!dat.start(testing::paste(background, target, at(0)), Scene::box(at(0))).is_ok()) return {-1, 0.0, 0.0};
  for (int k = 1; k <= 26; ++k) {
    cv::Mat frame = testing::paste(background, target, at(k));
    const bool covered = k > 10 && k <= 16;
    if (covered) frame = testing::paste(frame, cover, at(k) - cv::Point{12, 12});
    const TrackFrame r = dat.process(frame);
    const bool noted = r.note.find("the tracker holds") != std::string::npos;
    if (noted != (r.mode == TrackMode::hold)) return {-1, 0.0, 0.0};
    if (noted) ++run.held;
    const double overlap = r.has_target() ? iou(r.box, Scene::box(at(k))) : 0.0;
    if (covered) run.covered_iou += overlap / 6.0;
    if (k > 16) run.after_iou = std::min(run.after_iou, overlap);
  }
  return run;
}

TEST(Dat, ACoveredTargetIsHeldNotFollowedAndTrackedWhenItShowsAgain) {
  const CoverRun held = track_through_a_cover(8), followed = track_through_a_cover(0);
  ASSERT_GE(held.held, 0) << "start refused, or a held frame not in mode hold";
  ASSERT_GE(followed.held, 0);
  EXPECT_GE(held.held, 5);  // of the 6 covered frames
  EXPECT_EQ(followed.held, 0);
  EXPECT_GT(held.covered_iou, 0.8);
  EXPECT_GT(held.covered_iou, followed.covered_iou + 0.15);
  EXPECT_GT(held.after_iou, 0.9);
}

// With a detector (a textured target) a covered frame is lost and searched; the tracker, kept
// running meanwhile, used to learn a long cover and re-acquire it (here after 8 of the 20 covered
// frames, the "track" then on the cover). Held while its cues doubt it, it does not: every
// covered frame is lost, and the detector finds the target on the first frame it shows again.
TEST(Dat, ALongCoverIsNotReacquiredAndTheTargetIsDetectedWhenItShowsAgain) {
  const cv::Mat background = testing::textured_image({480, 360}, 51);
  const cv::Mat target = testing::textured_image({160, 120}, 52, 160);
  const cv::Mat cover = testing::textured_image({184, 144}, 53, 40);
  const auto at = [](int k) { return cv::Point{100 + 3 * k, 80 + 2 * k}; };
  for (const int hold_frames : {8, 0}) {
    SCOPED_TRACE("hold_frames " + std::to_string(hold_frames));
    TargetTrackerConfig c;
    c.hold_frames = hold_frames;
    TargetTracker dat(c);
    ASSERT_TRUE(dat.start(testing::paste(background, target, at(0)), Scene::box(at(0))).is_ok());
    ASSERT_TRUE(dat.model_quality().textured);
    int tracked_on_the_cover = 0;
    for (int k = 1; k <= 30; ++k) {
      const cv::Mat frame = testing::paste(testing::paste(background, target, at(k)), cover, at(k) - cv::Point{12, 12});
      const TrackFrame r = dat.process(k <= 10 ? testing::paste(background, target, at(k)) : frame);
      if (k > 10 && r.has_target()) ++tracked_on_the_cover;
    }
    if (hold_frames > 0) {
      // The servo's appearance update would take the cover for the target: refused while held.
      const Status refused = dat.update_model(
          testing::paste(testing::paste(background, target, at(30)), cover, at(30) - cv::Point{12, 12}),
          Scene::box(at(30)));
      EXPECT_NE(refused.message().find("the tracker holds"), std::string::npos) << refused.message();
    }
    const TrackFrame shown = dat.process(testing::paste(background, target, at(31)));
    if (hold_frames > 0) {
      EXPECT_EQ(tracked_on_the_cover, 0);
      EXPECT_TRUE(dat.update_model(testing::paste(background, target, at(31)), Scene::box(at(31))).is_ok());
      EXPECT_EQ(shown.mode, TrackMode::detect) << shown.note;
      EXPECT_GT(iou(shown.box, Scene::box(at(31))), 0.9);
    } else {
      EXPECT_GE(tracked_on_the_cover, 5);  // re-acquired on the cover
    }
  }
}

// A textureless target (no detector) of its own colour, an orange shaded disc on a grey textured
// background, leaves the view on the left and is out of it for 20 frames, then shows again
// elsewhere (the vehicle turned). Without the colour search the tracker, left at the edge where it
// lost the target, never finds it again; with it the target is found on the frames it shows, and
// nothing is found while it is out of view.
struct OutOfViewRun {
  int lost_while_out = -1;  // of the 20 frames out of view
  int found_within = -1;    // frames after showing again until a box with IoU > 0.5 (-1: never)
  double last_iou = 0.0;    // on the last frame
};
OutOfViewRun track_a_textureless_target_out_of_view(bool colour_search) {
  cv::Mat grey;
  cv::cvtColor(testing::textured_image({480, 360}, 61), grey, cv::COLOR_BGR2GRAY);
  grey.convertTo(grey, CV_8U, 0.35, 80.0);  // a low-contrast seabed
  cv::Mat background;
  cv::cvtColor(grey, background, cv::COLOR_GRAY2BGR);
  cv::Mat target(64, 64, CV_8UC3, cv::Scalar::all(0));
  cv::Mat mask(64, 64, CV_8U, cv::Scalar(0));
  for (int r = 30; r > 0; r -= 2) {  // shaded: brighter to the centre
    cv::circle(target, {32, 32}, r, cv::Scalar(20, 120 + 3 * (30 - r), 230), cv::FILLED, cv::LINE_AA);
  }
  cv::circle(mask, {32, 32}, 30, cv::Scalar(255), cv::FILLED);
  const auto frame_at = [&](cv::Point at) {
    cv::Mat f = background.clone();
    const cv::Rect inside = cv::Rect{at, target.size()} & cv::Rect{0, 0, f.cols, f.rows};
    if (inside.area() > 0) {
      const cv::Rect from{inside.tl() - at, inside.size()};
      target(from).copyTo(f(inside), mask(from));
    }
    return f;
  };
  const auto box_at = [](cv::Point at) { return cv::Rect2d{double(at.x), double(at.y), 64, 64}; };
  TargetTrackerConfig c;
  c.model.min_keypoints = 100000;  // no detector
  c.colour_search = colour_search;
  TargetTracker dat(c);
  OutOfViewRun run;
  if (!dat.start(frame_at({100, 120}), box_at({100, 120})).is_ok() || dat.model_quality().textured) return run;
  run.lost_while_out = 0;
  for (int k = 1; k <= 16; ++k) (void)dat.process(frame_at({100 - 8 * k, 120 + k}));  // out by frame 16
  for (int k = 0; k < 20; ++k) {
    if (dat.process(background).mode == TrackMode::lost) ++run.lost_while_out;
  }
  const cv::Point there{300, 220};
  for (int k = 0; k < 10; ++k) {
    const cv::Point at = there + cv::Point{-2 * k, -k};
    const TrackFrame r = dat.process(frame_at(at));
    const double overlap = r.has_target() ? iou(r.box, box_at(at)) : 0.0;
    if (run.found_within < 0 && overlap > 0.5) run.found_within = k;
    run.last_iou = overlap;
  }
  return run;
}

TEST(Dat, ATexturelessTargetThatLeftTheViewIsFoundAgainByItsColours) {
  const OutOfViewRun searched = track_a_textureless_target_out_of_view(true);
  const OutOfViewRun unsearched = track_a_textureless_target_out_of_view(false);
  ASSERT_GE(searched.lost_while_out, 0) << "start refused, or the target is textured";
  EXPECT_EQ(searched.lost_while_out, 20);  // nothing of its colours to find meanwhile
  EXPECT_EQ(unsearched.lost_while_out, 20);
  EXPECT_GE(searched.found_within, 0);
  EXPECT_LE(searched.found_within, 2);
  EXPECT_GT(searched.last_iou, 0.7);
  EXPECT_EQ(unsearched.found_within, -1);
}

// The stream's resolution halves (a camera reconfigured): the tracker is reset, and the textureless
// target is found again by its colours at half its size.
TEST(Dat, ATexturelessTargetIsFoundByItsColoursAfterTheFrameSizeChanges) {
  cv::Mat grey;
  cv::cvtColor(testing::textured_image({480, 360}, 62), grey, cv::COLOR_BGR2GRAY);
  grey.convertTo(grey, CV_8U, 0.35, 80.0);
  cv::Mat frame;
  cv::cvtColor(grey, frame, cv::COLOR_GRAY2BGR);
  cv::circle(frame, {232, 152}, 30, cv::Scalar(20, 140, 230), cv::FILLED, cv::LINE_AA);
  TargetTrackerConfig c;
  c.model.min_keypoints = 100000;  // no detector
  TargetTracker dat(c);
  ASSERT_TRUE(dat.start(frame, {200, 120, 64, 64}).is_ok());
  ASSERT_FALSE(dat.model_quality().textured);
  ASSERT_EQ(dat.process(frame).mode, TrackMode::track);
  cv::Mat half;
  cv::resize(frame, half, {240, 180}, 0, 0, cv::INTER_AREA);
  const cv::Rect2d truth{100, 60, 32, 32};
  const TrackFrame changed = dat.process(half);
  EXPECT_NE(changed.note.find("frame size changed"), std::string::npos) << changed.note;
  ASSERT_EQ(changed.mode, TrackMode::detect) << changed.note;  // the tracker was reset: restarted on the colours
  EXPECT_GT(iou(changed.box, truth), 0.6) << changed.note;
  TrackFrame next = dat.process(half);
  EXPECT_TRUE(next.has_target()) << next.note;
  EXPECT_GT(iou(next.box, truth), 0.6) << next.note;
}

TEST(Dat, ModeNamesMatchTheWire) {
  EXPECT_EQ(to_string(TrackMode::detect), "detect");
  EXPECT_EQ(to_string(TrackMode::track), "track");
  EXPECT_EQ(to_string(TrackMode::lost), "lost");
  EXPECT_EQ(to_string(TrackMode::hold), "hold");
  EXPECT_EQ(static_cast<int>(TrackMode::detect), 0);
  EXPECT_EQ(static_cast<int>(TrackMode::track), 1);
  EXPECT_EQ(static_cast<int>(TrackMode::lost), 2);
  EXPECT_EQ(static_cast<int>(TrackMode::hold), 3);
}

}  // namespace
}  // namespace superion::vision
