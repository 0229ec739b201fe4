// One suite for every tracker and for DAT with every tracker: the same generated sequences — a
// textured patch moving, growing and shrinking, and partly occluded, on a textured background —
// and IoU thresholds a tracker that stays put, drifts or ignores scale fails.
#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "superion/vision/kcf.h"
#include "superion/vision/target_tracker.h"
#include "superion/vision/track_metrics.h"
#include "superion/vision/tracker_factory.h"
#include "synthetic_scene.h"

namespace superion::vision {
namespace {

// A patch of side `side(k)` centred at `centre(k)`, optionally with an occluder over its left part.
struct Sequence {
  cv::Mat background, texture;  // texture: the target at 2x, resized per frame
  int frames = 40;
  double (*side)(int) = nullptr;
  cv::Point2d (*centre)(int) = nullptr;
  bool occluded = false;

  cv::Rect2d truth(int k) const {
    const double s = side(k);
    const cv::Point2d c = centre(k);
    return {std::round(c.x - 0.5 * s), std::round(c.y - 0.5 * s), std::round(s), std::round(s)};
  }
  cv::Mat frame(int k) const {
    const cv::Rect2d box = truth(k);
    cv::Mat patch;
    cv::resize(texture, patch, cv::Size{int(box.width), int(box.height)}, 0, 0, cv::INTER_AREA);
    cv::Mat f = testing::paste(background, patch, box.tl());
    if (occluded && k >= 15 && k < 23) {  // a flat grey board over the left 45 % of the target
      cv::rectangle(f, cv::Rect2d{box.x - 10, box.y - 10, 0.45 * box.width + 10, box.height + 20}, cv::Scalar(120, 110, 100),
                    cv::FILLED);
    }
    return f;
  }
};

Sequence make_sequence(double (*side)(int), cv::Point2d (*centre)(int), bool occluded) {
  return {testing::textured_image({360, 270}, 81), testing::textured_image({140, 140}, 82, 90), 40, side, centre, occluded};
}

// What the suite drives: a plain tracker or DAT, started on frame 0's box.
class Runner {
 public:
  explicit Runner(const std::string& name) {
    if (name.rfind("dat-", 0) == 0) {
      TargetTrackerConfig c;
      c.tracker = name.substr(4);
      dat_ = std::make_unique<TargetTracker>(c);
    } else {
      tracker_ = std::move(make_tracker(name)).value();
    }
  }
  bool start(const cv::Mat& frame, const cv::Rect2d& box) {
    return dat_ ? dat_->start(frame, box).is_ok() : tracker_->init(frame, box).is_ok();
  }
  cv::Rect2d step(const cv::Mat& frame) {  // empty when the target is not reported
    if (dat_) {
      const TrackFrame r = dat_->process(frame);
      return r.has_target() ? r.box : cv::Rect2d{};
    }
    const Result<TrackerUpdate> u = tracker_->update(frame);
    return u && u.value().ok ? u.value().box : cv::Rect2d{};
  }

 private:
  std::unique_ptr<Tracker> tracker_;
  std::unique_ptr<TargetTracker> dat_;
};

struct Scores {
  std::vector<double> iou;
  std::vector<double> centre_error;
};

Scores run(const std::string& name, const Sequence& seq) {
  Runner runner(name);
  Scores s;
  EXPECT_TRUE(runner.start(seq.frame(0), seq.truth(0)));
  for (int k = 1; k < seq.frames; ++k) {
    const cv::Rect2d box = runner.step(seq.frame(k));
    s.iou.push_back(iou(box, seq.truth(k)));
    s.centre_error.push_back(box.area() > 0 ? center_error_px(box, seq.truth(k)) : 1e9);
  }
  return s;
}

double mean(const std::vector<double>& v, std::size_t from = 0) {
  double sum = 0.0;
  for (std::size_t i = from; i < v.size(); ++i) sum += v[i];
  return sum / double(v.size() - from);
}

struct TrackerCase {
  std::string name;
  bool estimates_scale;
};

class TrackerSequences : public ::testing::TestWithParam<TrackerCase> {};

TEST_P(TrackerSequences, FollowsAMovingPatch) {
  const Sequence seq = make_sequence([](int) { return 60.0; },
                                     [](int k) { return cv::Point2d{90 + 4.0 * k, 90 + 1.5 * k + 12 * std::sin(k / 4.0)}; }, false);
  const Scores s = run(GetParam().name, seq);
  EXPECT_GT(mean(s.iou), 0.75) << GetParam().name;
  EXPECT_GT(*std::min_element(s.iou.begin(), s.iou.end()), 0.5) << GetParam().name;
}

TEST_P(TrackerSequences, FollowsAGrowingAndShrinkingPatch) {
  // Side 50 -> 86 -> 50 px over 40 frames while drifting right.
  const Sequence seq = make_sequence([](int k) { return 50.0 + 36.0 * std::sin(CV_PI * k / 39.0); },
                                     [](int k) { return cv::Point2d{150 + 2.0 * k, 130}; }, false);
  const Scores s = run(GetParam().name, seq);
  std::vector<double> errors = s.centre_error;
  std::nth_element(errors.begin(), errors.begin() + errors.size() / 2, errors.end());
  EXPECT_LT(errors[errors.size() / 2], 8.0) << "median centre error";  // a fixed-size box may lose it at the ends
  if (GetParam().estimates_scale) {
    for (std::size_t i = 0; i < s.centre_error.size(); ++i) EXPECT_LT(s.centre_error[i], 12.0) << "frame " << i + 1;
    EXPECT_GT(mean(s.iou), 0.7) << GetParam().name;
    EXPECT_GT(s.iou[18], 0.6) << "largest size";  // a fixed 50 px box scores (50/86)^2 = 0.34 here
  }
}

TEST_P(TrackerSequences, RecoversFromAPartialOcclusion) {
  const Sequence seq = make_sequence([](int) { return 64.0; }, [](int k) { return cv::Point2d{100 + 3.0 * k, 120 + 1.0 * k}; },
                                     true);
  const Scores s = run(GetParam().name, seq);
  EXPECT_GT(mean(s.iou, 25), 0.65) << GetParam().name << ": after the occlusion";
  EXPECT_GT(mean(s.iou, 0), 0.5) << GetParam().name;
}

// Our KCF with its options over `seq`: the mean IoU, and over the second half the mean
// |log(reported side / true side)| and the mean lead of the box's centre over the target's along
// the unit vector `direction` (px).
struct KcfRun {
  double mean_iou = 0.0;
  double scale_error = 0.0;
  double lead = 0.0;
};
KcfRun kcf_run(const KcfConfig& config, const Sequence& seq, const cv::Point2d& direction = {}) {
  TrackerOptions options;
  options.kcf = config;
  std::unique_ptr<Tracker> tracker = std::move(make_tracker("kcf", options)).value();
  EXPECT_TRUE(tracker->init(seq.frame(0), seq.truth(0)).is_ok());
  KcfRun run;
  for (int k = 1; k < seq.frames; ++k) {
    const Result<TrackerUpdate> u = tracker->update(seq.frame(k));
    EXPECT_TRUE(u && u.value().ok) << k;
    run.mean_iou += u ? iou(u.value().box, seq.truth(k)) : 0.0;
    if (k >= seq.frames / 2) {
      const cv::Rect2d t = seq.truth(k);
      run.scale_error += u ? std::abs(std::log(std::sqrt(u.value().box.area()) / t.width)) : 10.0;
      if (u) {
        const cv::Rect2d& b = u.value().box;
        run.lead += (cv::Point2d{b.x + 0.5 * b.width, b.y + 0.5 * b.height} -
                     cv::Point2d{t.x + 0.5 * t.width, t.y + 0.5 * t.height}).dot(direction);
      }
    }
  }
  run.mean_iou /= seq.frames - 1;
  run.scale_error /= seq.frames - seq.frames / 2;
  run.lead /= seq.frames - seq.frames / 2;
  return run;
}
double kcf_mean_iou(const KcfConfig& config, const Sequence& seq) { return kcf_run(config, seq).mean_iou; }

TEST(KcfOptions, InterpolatedScalesFollowAGrowingAndShrinkingPatch) {
  const Sequence seq = make_sequence([](int k) { return 50.0 + 36.0 * std::sin(CV_PI * k / 39.0); },
                                     [](int k) { return cv::Point2d{150 + 2.0 * k, 130}; }, false);
  KcfConfig config;
  config.scale.sampled_scales = 17;  // fDSST
  EXPECT_GT(kcf_mean_iou(config, seq), 0.7);
}

// A target that grows by half a scale step and then keeps its size (100 px, then 101: 0.5 steps of
// DSST's 1.02): the sampled scales are a whole step apart, so without the refinement the box ends
// about 1 % off (at 100 or 102 px) and stays there, as the model learns the view at that scale. The
// parabola through the peak and its neighbours puts it between the steps. Measured with bacf (DAT's
// filter; its scale samples 0.16 of the target's area), the mean |log(side / true side)| over the
// second half: 0.0003 refined, 0.0099 without. KcfConfig's default 512 px samples (a 22 px side
// here) do not resolve 1 %: 0.0102 and 0.0100.
TEST(KcfOptions, TheScaleIsRefinedBelowAStep) {
  const Sequence seq{testing::textured_image({400, 300}, 81), testing::textured_image({140, 140}, 82, 90), 60,
                     [](int k) { return k < 10 ? 100.0 : 101.0; }, [](int k) { return cv::Point2d{170 + 0.5 * k, 130}; },
                     false};
  KcfConfig quantised = bacf_config();
  quantised.scale.refine_peak = false;
  const double refined = kcf_run(bacf_config(), seq).scale_error, stepped = kcf_run(quantised, seq).scale_error;
  EXPECT_LT(refined, 0.003);
  EXPECT_GT(stepped, 0.006);
}

// A small target (a 12 px patch: a 30 px window, 3x3 cells of 4 px over the target at its own
// resolution) is worked on at min_template_size_px (64 px by default), so that fHOG has cells over
// it. Measured: mean IoU 0.98 with both filters, 0.84 (kcf) and 0.89 (bacf) at its own resolution.
TEST(KcfOptions, ASmallTargetIsEnlargedToTheMinimumTemplate) {
  const Sequence seq = make_sequence([](int) { return 12.0; },
                                     [](int k) { return cv::Point2d{120 + 1.7 * k, 100 + 0.8 * k + 4 * std::sin(k / 4.0)}; }, false);
  for (const KcfConfig& config : {KcfConfig{}, bacf_config()}) {
    KcfConfig own_resolution = config;
    own_resolution.min_template_size_px = 16.0;  // below the 30 px window: not enlarged
    const double enlarged = kcf_mean_iou(config, seq), own = kcf_mean_iou(own_resolution, seq);
    EXPECT_GT(enlarged, 0.95) << int(config.filter);
    EXPECT_GT(enlarged - own, 0.05) << int(config.filter) << ": " << own;
  }
}

// A large target with a fine texture (150 px shrinking to 79 px; a 40 px tile of small shapes) on
// bacf: its scale samples at a quarter of its area up to max_model_area_px (3072 in bacf_config),
// against DSST's fixed 512 px, at which one sample pixel averages 44 of the target's and the fine
// texture is lost. Measured: mean IoU 0.88 against 0.83; scale error over the second half 6.6 %
// against 10.8 % (with DSST's whole steps, refine_peak off: 0.87 against 0.71, 7.8 % against 27 %).
TEST(KcfOptions, ALargeTargetsScaleIsJudgedOnMoreDetail) {
  cv::Mat fine;
  cv::repeat(testing::textured_image({40, 40}, 92, 30), 8, 8, fine);
  Sequence seq{testing::textured_image({480, 400}, 91), fine(cv::Rect{0, 0, 300, 300}).clone(), 60,
               [](int k) { return 150.0 - 1.2 * k; }, [](int k) { return cv::Point2d{220 + 1.5 * k, 190 + 0.5 * k}; },
               false};
  KcfConfig fixed = bacf_config();
  fixed.scale.max_model_area_px = fixed.scale.model_area_px;
  const KcfRun detailed = kcf_run(bacf_config(), seq), dsst = kcf_run(fixed, seq);
  EXPECT_GT(detailed.mean_iou, 0.85);
  EXPECT_GT(detailed.mean_iou - dsst.mean_iou, 0.03) << dsst.mean_iou;
  EXPECT_LT(detailed.scale_error, 0.09);
  EXPECT_GT(dsst.scale_error, 1.4 * detailed.scale_error) << dsst.scale_error;
}

// A fast target, 24 px moving 20 px a frame over a static textured background (14 frames): without
// the motion prediction (KcfConfig::motion_prediction, 1 in bacf_config) the window is centred at
// the last position, and the cosine window pulls the peak back towards it, so the box trails the
// target; with it the window is centred where the target is expected. Measured over the second
// half, the mean lead of the box's centre along the motion: -1.72 px without, -0.51 px with.
TEST(KcfOptions, TheMotionPredictionTakesTheLagOutOfAMovingTarget) {
  const Sequence seq{testing::textured_image({360, 270}, 81), testing::textured_image({140, 140}, 82, 90), 14,
                     [](int) { return 24.0; }, [](int k) { return cv::Point2d{40 + 20.0 * k, 130}; }, false};
  KcfConfig still = bacf_config();
  still.motion_prediction = 0.0;
  const cv::Point2d along_x{1.0, 0.0};
  const double predicted = kcf_run(bacf_config(), seq, along_x).lead, trailing = kcf_run(still, seq, along_x).lead;
  EXPECT_LT(trailing, -1.0);
  EXPECT_GT(predicted, 0.5 * trailing);
}

std::vector<TrackerCase> all_cases() {
  std::vector<TrackerCase> cases;
  for (const std::string& name : tracker_names()) {
    const bool scale = name == "kcf" || name == "bacf" || name == "opencv-csrt";
    cases.push_back({name, scale});
    cases.push_back({"dat-" + name, scale});
  }
  return cases;
}

INSTANTIATE_TEST_SUITE_P(AllTrackers, TrackerSequences, ::testing::ValuesIn(all_cases()),
                         [](const ::testing::TestParamInfo<TrackerCase>& param_info) {
                           std::string name = param_info.param.name;
                           for (char& c : name) c = std::isalnum(static_cast<unsigned char>(c)) ? c : '_';
                           return name;
                         });

}  // namespace
}  // namespace superion::vision
