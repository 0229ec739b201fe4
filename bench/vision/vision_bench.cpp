// Google Benchmarks of engine/vision, on one core (cv::setNumThreads(1)) and generated images:
// detection on a 640x480 frame (with the plain full-resolution OpenCV baseline beside it), one
// tracking step of every tracker and of DAT on a 640x360 stream with a ~100x100 target, PHOG of
// an ROI, and the robust homography fit.
#include <benchmark/benchmark.h>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include <cstdint>
#include <memory>
#include <string_view>
#ifdef __GLIBC__
#include <malloc.h>
#endif
#include <vector>

#include "background_aware_filter.h"
#include "superion/vision/baseline_detector.h"
#include "superion/vision/detector.h"
#include "superion/vision/homography.h"
#include "superion/vision/correlation.h"
#include "superion/vision/fhog.h"
#include "superion/vision/phog.h"
#include "superion/vision/target_tracker.h"
#include "superion/vision/tracker_factory.h"
#include "synthetic_scene.h"

namespace {

using namespace superion::vision;

const cv::Matx33d kView{0.85, 0.18, 40, -0.12, 0.9, 60, 1.5e-4, -1e-4, 1};
const cv::Rect2d kRoi{160, 120, 320, 240};

struct DetectionScene {
  DetectionScene() {
    scene = testing::textured_image({640, 480}, 31);
    cv::warpPerspective(scene, view, cv::Mat(kView), scene.size(), cv::INTER_LINEAR, cv::BORDER_REFLECT);
  }
  cv::Mat scene, view;
};

const DetectionScene& detection_scene() {
  static const DetectionScene s;
  return s;
}

void BM_Detect640x480(benchmark::State& state) {
  const DetectionScene& s = detection_scene();
  Detector detector;
  if (!detector.set_model(build_target_model(s.scene, kRoi, TargetModelConfig{}).value())) {
    state.SkipWithError("model");
    return;
  }
  int inliers = 0;
  for (auto _ : state) {
    const DetectionResult r = detector.detect(s.view).value();
    inliers = r.inliers;
    benchmark::DoNotOptimize(r.H_frame_model);
  }
  state.counters["inliers"] = inliers;
}
BENCHMARK(BM_Detect640x480)->Unit(benchmark::kMillisecond);

void BM_BaselineDetect640x480(benchmark::State& state) {
  const DetectionScene& s = detection_scene();
  BaselineDetector baseline;
  if (!baseline.set_model(s.scene, kRoi)) {
    state.SkipWithError("model");
    return;
  }
  int inliers = 0;
  for (auto _ : state) {
    const DetectionResult r = baseline.detect(s.view).value();
    inliers = r.inliers;
    benchmark::DoNotOptimize(r.H_frame_model);
  }
  state.counters["inliers"] = inliers;
}
BENCHMARK(BM_BaselineDetect640x480)->Unit(benchmark::kMillisecond);

// A textured target drifting back and forth over a textured view for 40 frames: from `start`
// (its top-left corner) by `step` px a frame for 20 frames, then back.
struct DriftingStream {
  DriftingStream(const cv::Size& view, const cv::Size& target_size, std::uint64_t seed, int shapes,
                 const cv::Point& start, const cv::Point& step)
      : box(start.x, start.y, target_size.width, target_size.height) {
    const cv::Mat background = testing::textured_image(view, seed);
    const cv::Mat target = testing::textured_image(target_size, seed + 1, shapes);
    for (int k = 0; k < 40; ++k) {
      const int n = k < 20 ? k : 40 - k;
      frames.push_back(testing::paste(background, target, start + n * step));
    }
  }
  cv::Rect2d box;  // the first frame's
  std::vector<cv::Mat> frames;
};

// 640x360 with a 100x100 target.
struct TrackingStream : DriftingStream {
  TrackingStream() : DriftingStream({640, 360}, {100, 100}, 61, 120, {200, 120}, {3, 2}) {}
};

// 352x288 with a small, tall target (20x56; Crossing's pedestrian is about 17x50): DAT's scale and
// rotation samples keep a floor of 512 px each, so its cost shrinks less than the target does.
struct SmallTargetStream : DriftingStream {
  SmallTargetStream() : DriftingStream({352, 288}, {20, 56}, 63, 12, {120, 100}, {2, 1}) {}
};

// Our KCF's rotation filter (kcf, bacf): off, on, or on without its turn search (the search's
// own cost on a stream where it never searches the whole circle: one view a frame).
enum class Rotation { off, on, without_search };

template <typename Stream>
void BM_TrackerStep(benchmark::State& state, const std::string& name, Rotation rotation) {
  static const Stream s;
  TrackerOptions options;
  for (RotationFilterConfig* r : {&options.kcf.rotation, &options.bacf.rotation}) {
    r->enabled = rotation != Rotation::off;
    if (rotation == Rotation::without_search) r->search_step_deg = 0.0;
  }
  std::unique_ptr<Tracker> tracker = make_tracker(name, options).value();
  if (!tracker->init(s.frames[0], s.box)) {
    state.SkipWithError("init");
    return;
  }
  std::size_t k = 1;
  for (auto _ : state) {
    benchmark::DoNotOptimize(tracker->update(s.frames[k]));
    k = (k + 1) % s.frames.size();
  }
}

template <typename Stream>
void BM_DatStep(benchmark::State& state, const std::string& tracker) {
  static const Stream s;
  TargetTrackerConfig config;
  config.tracker = tracker;
  TargetTracker dat(config);
  if (!dat.start(s.frames[0], s.box)) {
    state.SkipWithError("start");
    return;
  }
  std::size_t k = 1;
  int lost = 0;
  for (auto _ : state) {
    const TrackFrame r = dat.process(s.frames[k]);
    lost += r.has_target() ? 0 : 1;
    k = (k + 1) % s.frames.size();
  }
  state.counters["lost_frames"] = lost;
}

void register_tracking_benchmarks() {
  for (const std::string& name : tracker_names()) {
    benchmark::RegisterBenchmark(("BM_TrackerStep640x360/" + name).c_str(), BM_TrackerStep<TrackingStream>, name,
                                 Rotation::off)
        ->Unit(benchmark::kMillisecond);
    if (name == "kcf" || name == "bacf") {
      benchmark::RegisterBenchmark(("BM_TrackerStep640x360/" + name + "+rot").c_str(), BM_TrackerStep<TrackingStream>,
                                   name, Rotation::on)
          ->Unit(benchmark::kMillisecond);
      benchmark::RegisterBenchmark(("BM_TrackerStep640x360/" + name + "+rot-search").c_str(),
                                   BM_TrackerStep<TrackingStream>, name, Rotation::without_search)
          ->Unit(benchmark::kMillisecond);
    }
    benchmark::RegisterBenchmark(("BM_DatStep640x360/" + name).c_str(), BM_DatStep<TrackingStream>, name)
        ->Unit(benchmark::kMillisecond);
  }
  // DAT with its default tracker on the small target, and CSRT alone there (the evaluator's ratio).
  benchmark::RegisterBenchmark("BM_DatStepSmall352x288/bacf", BM_DatStep<SmallTargetStream>, "bacf")
      ->Unit(benchmark::kMillisecond);
  benchmark::RegisterBenchmark("BM_TrackerStepSmall352x288/opencv-csrt", BM_TrackerStep<SmallTargetStream>,
                               "opencv-csrt", Rotation::off)
      ->Unit(benchmark::kMillisecond);
}

void BM_Phog(benchmark::State& state) {
  const int side = int(state.range(0));
  const cv::Mat frame = testing::textured_image({640, 480}, 71);
  const cv::Rect2d roi{100, 100, double(side), double(side)};
  const PhogConfig config;
  for (auto _ : state) benchmark::DoNotOptimize(compute_phog(frame, roi, config));
}

// The background-aware filter's learning step (ADMM with the default iterations) and its
// detection, on the 32 x 32 cells x 34 channels of a ~100x100 target's window (padding 1.5).
void BM_BackgroundAwareFilter(benchmark::State& state) {
  const cv::Size cells{32, 32};
  cv::RNG rng(5);
  std::vector<cv::Mat> planes(34);
  for (cv::Mat& p : planes) {
    p.create(cells, CV_32F);
    rng.fill(p, cv::RNG::UNIFORM, 0.0, 0.3);
  }
  detail::BackgroundAwareFilter filter;
  filter.init(gaussian_labels(cells, 1.0), {10, 10, 13, 13});
  std::vector<cv::Mat> spectra;
  detail::BackgroundAwareFilter::transform(planes, cosine_window(cells), spectra);
  filter.learn(spectra, 1.0);
  const bool learn = state.range(0) == 1;
  for (auto _ : state) {
    if (learn) {
      filter.learn(spectra, 0.02);
    } else {
      benchmark::DoNotOptimize(filter.response(spectra));
    }
  }
}
BENCHMARK(BM_BackgroundAwareFilter)->ArgName("learn")->Arg(0)->Arg(1)->Unit(benchmark::kMicrosecond);

BENCHMARK(BM_Phog)->Arg(50)->Arg(100)->Arg(200)->Unit(benchmark::kMicrosecond);

// fHOG of a grey patch (4 px cells): 12x40 is a scale sample of a small target (Crossing's
// pedestrian at the scale filter's 512 px), 48x64 one of a large target (3072 px), 128x128 a
// translation window.
void BM_Fhog(benchmark::State& state) {
  const cv::Size size{int(state.range(0)), int(state.range(1))};
  cv::Mat patch;
  cv::cvtColor(testing::textured_image(size, 73), patch, cv::COLOR_BGR2GRAY);
  std::vector<cv::Mat> planes;
  for (auto _ : state) {
    compute_fhog(patch, 4, planes);
    benchmark::DoNotOptimize(planes[0].data);
  }
}
BENCHMARK(BM_Fhog)->Args({12, 40})->Args({48, 64})->Args({128, 128})->Unit(benchmark::kMicrosecond);

void BM_FitHomography(benchmark::State& state) {
  // 300 correspondences, 60 % outliers.
  cv::RNG rng(7);
  std::vector<cv::Point2f> model, frame;
  for (int i = 0; i < 300; ++i) {
    const cv::Point2d p{rng.uniform(0.0, 640.0), rng.uniform(0.0, 480.0)};
    const cv::Vec3d q = kView * cv::Vec3d{p.x, p.y, 1};
    model.emplace_back(p);
    if (i % 5 < 3) {
      frame.emplace_back(float(rng.uniform(0.0, 640.0)), float(rng.uniform(0.0, 480.0)));
    } else {
      frame.emplace_back(float(q[0] / q[2] + rng.gaussian(0.7)), float(q[1] / q[2] + rng.gaussian(0.7)));
    }
  }
  HomographyConfig config;
  config.estimator = state.range(0) == 0 ? RobustEstimator::ransac : RobustEstimator::magsac;
  for (auto _ : state) benchmark::DoNotOptimize(fit_homography(model, frame, config));
  state.SetLabel(state.range(0) == 0 ? "ransac" : "magsac");
}
BENCHMARK(BM_FitHomography)->Arg(0)->Arg(1)->Unit(benchmark::kMicrosecond);

}  // namespace

int main(int argc, char** argv) {
  cv::setNumThreads(1);  // one core, as the targets are stated
  // --keep_freed_memory: keep freed memory in the process, as a tuned real-time process would;
  // otherwise the large per-call buffers of SIFT and CSRT go back to the kernel after each call and
  // are page-faulted in again (docs/vision.md). Off by default: a plain process.
  for (int i = 1; i < argc; ++i) {
    if (std::string_view{argv[i]} != "--keep_freed_memory") continue;
#ifdef __GLIBC__
    mallopt(M_MMAP_THRESHOLD, 64 << 20);
    mallopt(M_TRIM_THRESHOLD, 512 << 20);
#endif
    for (int j = i; j + 1 < argc; ++j) argv[j] = argv[j + 1];
    --argc;
    break;
  }
  register_tracking_benchmarks();
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
