// The vision evaluators of superion-eval:
//   track       OTB-style tracking scores (success AUC, precision at 20 px, fps) of DAT and of the
//               plain trackers, several in one run so that speed ratios come from the same run;
//               --tre / --sre add the OTB robustness runs, --degrade a degraded copy of the sequence;
//   plot-success the OTB success plot (PNG) of track --json output, one panel per sequence;
//   homography  detection on an Oxford affine set (img1 is the model), corner error and time, with
//               the plain full-resolution OpenCV pipeline (SIFT + FlannBasedMatcher + RANSAC)
//               measured in the same run as the speed baseline.
// Frames are decoded before the timed calls; times are tracker / detector time only.
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

#include <algorithm>
#include <cctype>
#include <chrono>
#include <cmath>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <limits>
#ifdef __GLIBC__
#include <malloc.h>
#endif
#include <memory>
#include <optional>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "eval_commands.h"
#include "json_value.h"
#include "success_plot.h"
#include "track_protocols.h"
#include "superion/vision/baseline_detector.h"
#include "superion/vision/detector.h"
#include "superion/vision/otb_groundtruth.h"
#include "superion/vision/quad.h"
#include "superion/vision/target_model.h"
#include "superion/vision/target_tracker.h"
#include "superion/vision/track_metrics.h"
#include "superion/vision/tracker_factory.h"

namespace superion::eval {
namespace {

namespace fs = std::filesystem;
namespace vision = superion::vision;
using Clock = std::chrono::steady_clock;

double ms_since(Clock::time_point start) {
  return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

// --keep-freed-memory: keep freed memory in the process. SIFT and CSRT allocate large buffers on
// every call; with glibc's default trim threshold that memory goes back to the kernel after each
// frame and is page-faulted in again on the next. A tuned real-time process would set this once at
// start-up; by default the evaluators measure a plain process. It applies to every method alike.
void keep_freed_memory(bool keep) {
#ifdef __GLIBC__
  if (!keep) return;
  mallopt(M_MMAP_THRESHOLD, 64 << 20);
  mallopt(M_TRIM_THRESHOLD, 512 << 20);
#else
  (void)keep;
#endif
}

// CPU time of the calling thread: on a machine shared with other work the wall time of a
// single-threaded call also counts the time it waited for a core; this does not.
double thread_cpu_ms() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return double(t.tv_sec) * 1e3 + double(t.tv_nsec) * 1e-6;
}

// ---- JSON output (one object, plain formatting) -------------------------------------------------

std::string json_number(double v, int precision = 4) {
  if (!std::isfinite(v)) return "null";
  std::ostringstream out;
  out << std::fixed << std::setprecision(precision) << v;
  return out.str();
}

std::string json_string(const std::string& s) {
  std::string out = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') out += '\\';
    if (static_cast<unsigned char>(c) < 0x20) continue;
    out += c;
  }
  return out + "\"";
}

class JsonObject {
 public:
  JsonObject& add(const std::string& key, const std::string& raw_value) {
    text_ += (text_.empty() ? "" : ", ") + json_string(key) + ": " + raw_value;
    return *this;
  }
  JsonObject& str(const std::string& key, const std::string& value) { return add(key, json_string(value)); }
  JsonObject& num(const std::string& key, double value, int precision = 4) {
    return add(key, json_number(value, precision));
  }
  JsonObject& integer(const std::string& key, long long value) { return add(key, std::to_string(value)); }
  JsonObject& boolean(const std::string& key, bool value) { return add(key, value ? "true" : "false"); }
  [[nodiscard]] std::string text() const { return "{" + text_ + "}"; }

 private:
  std::string text_;
};

std::string json_array(const std::vector<std::string>& items) {
  std::string out = "[";
  for (std::size_t i = 0; i < items.size(); ++i) out += (i ? ", " : "") + items[i];
  return out + "]";
}

double median(std::vector<double> v) {
  if (v.empty()) return std::numeric_limits<double>::quiet_NaN();
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 == 1 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

[[noreturn]] void fail(const std::string& message) {
  std::cerr << "superion-eval: " << message << "\n";
  throw CLI::RuntimeError(1);
}

std::vector<std::string> split_names(const std::vector<std::string>& args) {
  std::vector<std::string> names;
  for (const std::string& arg : args) {
    std::stringstream ss(arg);
    std::string name;
    while (std::getline(ss, name, ',')) {
      if (!name.empty()) names.push_back(name);
    }
  }
  return names;
}

// ---- track --------------------------------------------------------------------------------------

struct TrackArgs {
  std::string sequence;
  std::string groundtruth;
  std::vector<std::string> trackers;
  std::string baseline = "opencv-csrt";
  int max_frames = 0;
  int threads = 1;
  bool keep_freed_memory = false;
  bool json = false;
  bool tre = false;
  bool sre = false;
  std::string degrade;
  std::string boxes_dir;  // write each tracker's boxes (OTB format) here
};

// What the evaluation drives: the first frame and the operator's ROI, then one frame at a time.
class Method {
 public:
  virtual ~Method() = default;
  virtual superion::Status start(const cv::Mat& frame, const cv::Rect2d& roi) = 0;
  virtual std::optional<cv::Rect2d> step(const cv::Mat& frame) = 0;  // nullopt: no box this frame
  int detections = 0;
  int lost_frames = 0;
  int held_frames = 0;  // DAT's boxes predicted over a cover (mode hold), scored as boxes
};

class PlainTracker final : public Method {
 public:
  explicit PlainTracker(std::unique_ptr<vision::Tracker> tracker) : tracker_(std::move(tracker)) {}
  superion::Status start(const cv::Mat& frame, const cv::Rect2d& roi) override { return tracker_->init(frame, roi); }
  std::optional<cv::Rect2d> step(const cv::Mat& frame) override {
    const superion::Result<vision::TrackerUpdate> update = tracker_->update(frame);
    if (!update || !update.value().ok) {
      ++lost_frames;
      return std::nullopt;
    }
    return update.value().box;
  }

 private:
  std::unique_ptr<vision::Tracker> tracker_;
};

class Dat final : public Method {
 public:
  Dat(vision::TargetTrackerConfig config, bool verbose) : dat_(std::move(config)), verbose_(verbose) {}
  superion::Status start(const cv::Mat& frame, const cv::Rect2d& roi) override {
    const superion::Result<vision::TrackFrame> first = dat_.start(frame, roi);
    if (!first) return first.status();
    if (verbose_ && !first.value().note.empty()) std::cerr << "dat: " << first.value().note << "\n";
    return superion::Status::ok();
  }
  std::optional<cv::Rect2d> step(const cv::Mat& frame) override {
    const vision::TrackFrame result = dat_.process(frame);
    // Every run of the detector: a search after a loss, and a periodic re-detection (reported on
    // the frame after the one it ran on, when process() finishes that frame).
    if (result.detection_ran) ++detections;
    if (!result.has_target()) {
      ++lost_frames;
      return std::nullopt;
    }
    if (result.mode == vision::TrackMode::hold) ++held_frames;
    return result.box;
  }

 private:
  vision::TargetTracker dat_;
  bool verbose_ = true;
};

// "dat" is DAT with its default tracker (bacf: our KCF with the background-aware filter),
// "dat-<tracker>" DAT with that tracker (dat-kcf, dat-bacf, dat-struck, dat-opencv-kcf,
// dat-opencv-csrt), and a plain tracker name is that tracker alone. DAT's KCF estimates the
// rotation (dat_tracker_options); a "+upright" suffix on dat, dat-kcf or dat-bacf turns that off,
// and a "+rot" suffix on kcf or bacf turns it on as DAT has it, so that one run compares the two.
// verbose: DAT prints its start-up note (the robustness runs repeat the plain run's start quietly).
constexpr std::string_view kRotationSuffix = "+rot";
constexpr std::string_view kUprightSuffix = "+upright";

bool strip_suffix(std::string& name, std::string_view suffix) {
  if (name.size() <= suffix.size() || name.compare(name.size() - suffix.size(), suffix.size(), suffix) != 0) return false;
  name.resize(name.size() - suffix.size());
  return true;
}

std::unique_ptr<Method> make_method(std::string name, bool verbose = true) {
  const bool rotation = strip_suffix(name, kRotationSuffix);
  const bool upright = !rotation && strip_suffix(name, kUprightSuffix);
  if (name == "dat" || name.rfind("dat-", 0) == 0) {
    vision::TargetTrackerConfig config;
    if (name != "dat") config.tracker = name.substr(4);
    if (!vision::is_tracker_name(config.tracker) || rotation) return nullptr;
    if (upright && config.tracker != "kcf" && config.tracker != "bacf") return nullptr;
    if (upright) {
      config.trackers.kcf.rotation.enabled = false;
      config.trackers.bacf.rotation.enabled = false;
    }
    return std::make_unique<Dat>(config, verbose);
  }
  if (upright || (rotation && name != "kcf" && name != "bacf")) return nullptr;
  vision::TrackerOptions options;
  if (rotation) {
    const vision::TrackerOptions dat = vision::dat_tracker_options();
    options.kcf.rotation = dat.kcf.rotation;
    options.bacf.rotation = dat.bacf.rotation;
  }
  superion::Result<std::unique_ptr<vision::Tracker>> tracker = vision::make_tracker(name, options);
  if (!tracker) return nullptr;
  return std::make_unique<PlainTracker>(std::move(tracker).value());
}

std::vector<std::string> method_names() {
  std::vector<std::string> names{"dat"};
  for (const std::string& t : vision::tracker_names()) names.push_back("dat-" + t);
  for (const std::string& t : vision::tracker_names()) names.push_back(t);
  for (const char* t : {"dat", "dat-kcf", "dat-bacf"}) names.push_back(std::string(t) + std::string(kUprightSuffix));
  for (const char* t : {"kcf", "bacf"}) names.push_back(std::string(t) + std::string(kRotationSuffix));
  return names;
}

std::vector<fs::path> list_images(const fs::path& dir) {
  static const std::set<std::string> kExtensions{".jpg", ".jpeg", ".png", ".bmp", ".ppm", ".pgm", ".tif", ".tiff"};
  std::vector<fs::path> images;
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(dir, ec)) {
    std::string ext = entry.path().extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return char(std::tolower(c)); });
    if (entry.is_regular_file() && kExtensions.count(ext) != 0) images.push_back(entry.path());
  }
  std::sort(images.begin(), images.end());
  return images;
}

struct Sequence {
  std::string name;
  std::vector<fs::path> images;                  // frames first..first+frames-1 are scored
  std::vector<std::optional<cv::Rect2d>> truth;  // 0-based boxes, nullopt = absent
  std::size_t first = 0;                         // first frame with a box: the operator's ROI
  std::size_t frames = 0;
  Degradation degrade;  // applied to every decoded frame; truth is already in its coordinates
  std::vector<std::optional<cv::Rect2d>> original_truth;  // in the decoded frames' coordinates (occlude)
};

// Frame i as the trackers see it in a run that started at frame `start`: decoded, then degraded.
cv::Mat load_frame(const Sequence& seq, std::size_t i, std::size_t start) {
  cv::Mat frame = cv::imread(seq.images[i].string(), cv::IMREAD_UNCHANGED);
  if (frame.empty()) fail("cannot decode " + seq.images[i].string());
  return seq.degrade.empty() ? frame : seq.degrade.apply(frame, i, seq.original_truth[i], i - start);
}

Sequence load_sequence(const TrackArgs& args) {
  Sequence seq;
  const fs::path dir{args.sequence};
  seq.name = fs::path(dir).lexically_normal().filename().string();
  if (seq.name.empty()) seq.name = fs::path(dir).lexically_normal().parent_path().filename().string();
  seq.images = list_images(dir / "img");
  if (seq.images.empty()) fail("no images in " + (dir / "img").string());
  const fs::path gt_path = args.groundtruth.empty() ? dir / "groundtruth_rect.txt" : fs::path{args.groundtruth};
  std::ifstream in(gt_path);
  if (!in) fail("cannot read ground truth " + gt_path.string());
  std::stringstream text;
  text << in.rdbuf();
  auto truth = vision::parse_otb_groundtruth(text.str());
  if (!truth) fail(gt_path.string() + ": " + truth.error());
  seq.truth = std::move(truth).value();
  Result<Degradation> degrade = Degradation::parse(args.degrade);
  if (!degrade) fail("--degrade: " + degrade.error());
  seq.degrade = std::move(degrade).value();
  seq.original_truth = seq.truth;
  std::size_t available = std::min(seq.images.size(), seq.truth.size());
  if (seq.images.size() != seq.truth.size()) {
    std::cerr << "superion-eval: " << seq.images.size() << " images and " << seq.truth.size()
              << " ground-truth rows; using the first " << available << "\n";
  }
  if (!seq.degrade.empty()) {
    // reverse, fast: the copy's frames, and their truth, in the order it plays them; then the chain
    // fitted to that truth (edge, zoom, rotate) and the truth in the degraded frames' coordinates (OTB
    // frames all have one size).
    const std::vector<std::size_t> order = seq.degrade.order(available);
    std::vector<fs::path> played_images;
    Truth played_original;
    for (const std::size_t i : order) {
      played_images.push_back(seq.images[i]);
      played_original.push_back(seq.original_truth[i]);
    }
    const cv::Mat first_image = cv::imread(seq.images.front().string(), cv::IMREAD_UNCHANGED);
    if (first_image.empty()) fail("cannot decode " + seq.images.front().string());
    if (superion::Status s = seq.degrade.fit(played_original, first_image.size()); !s) fail("--degrade: " + s.message());
    seq.truth.clear();
    for (std::size_t k = 0; k < played_original.size(); ++k) {
      seq.truth.push_back(seq.degrade.box(played_original[k], first_image.size(), k));
    }
    seq.images = std::move(played_images);
    seq.original_truth = std::move(played_original);
    available = order.size();
  }
  while (seq.first < available && !seq.truth[seq.first]) ++seq.first;
  if (seq.first == available) fail("ground truth has no box");
  seq.frames = available - seq.first;
  if (args.max_frames > 0) seq.frames = std::min(seq.frames, std::size_t(args.max_frames));
  return seq;
}

struct TrackRun {
  std::string tracker;
  std::size_t start_frame = 0;  // image index of the first (initialisation) frame
  std::size_t frames = 0;
  std::size_t scored_frames = 0;
  double success_auc = 0.0;
  double precision_20px = 0.0;
  double fps = 0.0;      // frames per second of wall time in the tracker
  double cpu_fps = 0.0;  // frames per second of the thread's CPU time in the tracker
  double time_ms = 0.0;
  int detections = 0;
  int lost_frames = 0;
  int held_frames = 0;
  std::vector<double> success_curve;    // thresholds 0, 0.05, ..., 1; its mean is success_auc
  std::vector<double> precision_curve;  // 0, 1, ..., 50 px; element 20 is precision_20px
  std::vector<std::optional<cv::Rect2d>> boxes;  // per frame from start_frame, 0-based; nullopt: none
};

// One run: the tracker starts on frame `start` with `init` and runs to the end of the scored frames.
TrackRun run_tracker(const Sequence& seq, const std::string& name, std::size_t start, const cv::Rect2d& init,
                     bool verbose = false) {
  std::unique_ptr<Method> method = make_method(name, verbose);
  if (!method) {
    std::string known;
    for (const std::string& n : method_names()) known += (known.empty() ? "" : ", ") + n;
    fail("unknown tracker '" + name + "' (known: " + known + ")");
  }
  TrackRun run;
  run.tracker = name;
  run.start_frame = start;
  const std::size_t end = seq.first + seq.frames;
  std::vector<double> ious, errors;
  double time_ms = 0.0, cpu_ms = 0.0;
  for (std::size_t i = start; i < end; ++i) {
    const cv::Mat frame = load_frame(seq, i, start);  // decoded (and degraded) before timing
    std::optional<cv::Rect2d> box;
    const double cpu_start = thread_cpu_ms();
    const Clock::time_point start_time = Clock::now();
    if (i == start) {
      if (superion::Status s = method->start(frame, init); !s) {
        fail(name + ": start at frame " + std::to_string(i) + ": " + s.message());
      }
      box = init;
    } else {
      box = method->step(frame);
    }
    time_ms += ms_since(start_time);
    cpu_ms += thread_cpu_ms() - cpu_start;
    run.boxes.push_back(box);
    if (!seq.truth[i]) continue;  // target absent: not scored
    ious.push_back(box ? vision::iou(*box, *seq.truth[i]) : 0.0);
    errors.push_back(box ? vision::center_error_px(*box, *seq.truth[i]) : std::numeric_limits<double>::infinity());
  }
  run.frames = end - start;
  run.scored_frames = ious.size();
  run.success_auc = vision::success_auc(ious);
  run.precision_20px = vision::precision_at(errors, 20.0);
  run.success_curve = vision::success_curve(ious);
  run.precision_curve = vision::precision_curve(errors);
  run.time_ms = time_ms;
  run.fps = time_ms > 0.0 ? 1000.0 * double(run.frames) / time_ms : 0.0;
  run.cpu_fps = cpu_ms > 0.0 ? 1000.0 * double(run.frames) / cpu_ms : 0.0;
  run.detections = method->detections;
  run.lost_frames = method->lost_frames;
  run.held_frames = method->held_frames;
  return run;
}

// The plain (OPE) run: from the first frame with a box, initialised with it.
TrackRun run_tracker(const Sequence& seq, const std::string& name) {
  return run_tracker(seq, name, seq.first, *seq.truth[seq.first], true);
}

// TRE or SRE of one tracker: its runs, their mean AUC and mean success curve.
struct Robustness {
  std::vector<TrackRun> runs;
  std::vector<SrePerturbation> perturbations;  // SRE: one per run
  double mean_auc = 0.0;
  double frame_weighted_auc = 0.0;  // OTB's pooled score: the runs' frames scored together
  std::vector<double> success_curve;
};

void summarise(Robustness& r) {
  r.success_curve.assign(vision::kSuccessThresholds, 0.0);
  double weighted = 0.0, weight = 0.0;
  for (const TrackRun& run : r.runs) {
    r.mean_auc += run.success_auc / double(r.runs.size());
    for (std::size_t t = 0; t < r.success_curve.size(); ++t) r.success_curve[t] += run.success_curve[t] / double(r.runs.size());
    weighted += run.success_auc * double(run.scored_frames);
    weight += double(run.scored_frames);
  }
  r.frame_weighted_auc = weight > 0.0 ? weighted / weight : 0.0;
}

Robustness run_tre(const Sequence& seq, const std::string& name) {
  Robustness r;
  for (std::size_t start : tre_start_frames(seq.truth, seq.first, seq.frames)) {
    r.runs.push_back(run_tracker(seq, name, start, *seq.truth[start]));
  }
  summarise(r);
  return r;
}

Robustness run_sre(const Sequence& seq, const std::string& name) {
  Robustness r;
  r.perturbations = sre_perturbations();
  for (const SrePerturbation& p : r.perturbations) {
    r.runs.push_back(run_tracker(seq, name, seq.first, perturb(*seq.truth[seq.first], p)));
  }
  summarise(r);
  return r;
}

std::string curve_json(const std::vector<double>& curve) {
  std::vector<std::string> items;
  for (double v : curve) items.push_back(json_number(v));
  return json_array(items);
}

struct TrackerResult {
  TrackRun run;
  std::optional<Robustness> tre, sre;
};

std::string robustness_json(const Robustness& r, bool sre) {
  std::vector<std::string> runs;
  for (std::size_t i = 0; i < r.runs.size(); ++i) {
    const TrackRun& run = r.runs[i];
    JsonObject o;
    if (sre) {
      o.num("dx", r.perturbations[i].dx, 2).num("dy", r.perturbations[i].dy, 2).num("scale", r.perturbations[i].scale, 2);
    } else {
      o.integer("start_frame", static_cast<long long>(run.start_frame));
    }
    o.integer("frames", static_cast<long long>(run.frames))
        .integer("scored_frames", static_cast<long long>(run.scored_frames))
        .num("success_auc", run.success_auc)
        .num("precision_20px", run.precision_20px)
        .integer("lost_frames", run.lost_frames);
    runs.push_back(o.text());
  }
  return JsonObject{}
      .num("mean_auc", r.mean_auc)
      .num("frame_weighted_auc", r.frame_weighted_auc)
      .integer("run_count", static_cast<long long>(r.runs.size()))
      .add("success_curve", curve_json(r.success_curve))
      .add("runs", json_array(runs))
      .text();
}

JsonObject run_json(const Sequence& seq, const TrackerResult& result) {
  const TrackRun& run = result.run;
  JsonObject o;
  o.str("sequence", seq.name)
      .str("tracker", run.tracker)
      .integer("frames", static_cast<long long>(run.frames))
      .integer("scored_frames", static_cast<long long>(run.scored_frames))
      .num("success_auc", run.success_auc)
      .num("precision_20px", run.precision_20px)
      .num("fps", run.fps, 1)
      .num("cpu_fps", run.cpu_fps, 1)
      .integer("detections", run.detections)
      .integer("lost_frames", run.lost_frames)
      .integer("held_frames", run.held_frames)
      .add("success_curve", curve_json(run.success_curve))
      .add("precision_curve", curve_json(run.precision_curve));
  if (!seq.degrade.empty()) o.str("degrade", seq.degrade.spec());
  if (result.tre) o.add("tre", robustness_json(*result.tre, false));
  if (result.sre) o.add("sre", robustness_json(*result.sre, true));
  return o;
}

void print_robustness(const std::string& title, const std::vector<TrackerResult>& results, bool sre) {
  std::cout << title << "\n"
            << std::left << std::setw(18) << "tracker" << std::right << std::setw(10) << "mean_auc" << std::setw(10)
            << "weighted" << "  per-run success_auc\n";
  for (const TrackerResult& r : results) {
    const Robustness& rob = sre ? *r.sre : *r.tre;
    std::cout << std::left << std::setw(18) << r.run.tracker << std::right << std::fixed << std::setprecision(3)
              << std::setw(10) << rob.mean_auc << std::setw(10) << rob.frame_weighted_auc << " ";
    for (const TrackRun& run : rob.runs) std::cout << " " << run.success_auc;
    std::cout << "\n";
  }
}

// One x,y,w,h a frame (1-based pixels, 2 decimals), `absent` for a frame without a box.
void write_otb_boxes(const std::filesystem::path& path, const std::vector<std::optional<cv::Rect2d>>& boxes,
                     const char* absent) {
  std::ofstream out(path);
  for (const std::optional<cv::Rect2d>& b : boxes) {
    if (b) {
      out << std::fixed << std::setprecision(2) << b->x + 1.0 << ',' << b->y + 1.0 << ',' << b->width << ','
          << b->height << '\n';
    } else {
      out << absent << '\n';
    }
  }
  if (!out) fail("cannot write " + path.string());
}

void run_track(const TrackArgs& args) {
  cv::setNumThreads(args.threads);
  keep_freed_memory(args.keep_freed_memory);
  const Sequence seq = load_sequence(args);
  const std::vector<std::string> names = split_names(args.trackers);
  if (names.empty()) fail("no tracker given");
  std::vector<TrackerResult> results;
  std::vector<TrackRun> runs;
  for (const std::string& name : names) {
    results.push_back(TrackerResult{run_tracker(seq, name), std::nullopt, std::nullopt});
    runs.push_back(results.back().run);
  }
  if (!args.boxes_dir.empty()) {
    std::filesystem::create_directories(args.boxes_dir);
    for (const TrackRun& r : runs) {
      // OTB's layout: one x,y,w,h per frame, 1-based pixels; a frame without a box is 0,0,0,0.
      write_otb_boxes(std::filesystem::path(args.boxes_dir) / (r.tracker + ".txt"), r.boxes, "0,0,0,0");
    }
    // The truth the boxes were scored against, in the same layout and frames (a degraded copy's is
    // its own: reordered, scaled, cut or zoomed), NaN where there is none.
    const Truth scored(seq.truth.begin() + std::ptrdiff_t(seq.first),
                       seq.truth.begin() + std::ptrdiff_t(seq.first + seq.frames));
    write_otb_boxes(std::filesystem::path(args.boxes_dir) / "groundtruth_rect.txt", scored, "NaN,NaN,NaN,NaN");
  }
  // The robustness runs after every plain run, so that the plain runs' timings are alike.
  for (TrackerResult& r : results) {
    if (args.tre) r.tre = run_tre(seq, r.run.tracker);
    if (args.sre) r.sre = run_sre(seq, r.run.tracker);
  }

  const TrackRun* baseline = nullptr;
  for (const TrackRun& r : runs) {
    if (r.tracker == args.baseline) baseline = &r;
  }
  if (args.json) {
    if (runs.size() == 1) {
      std::cout << run_json(seq, results.front()).text() << "\n";
    } else {
      std::vector<std::string> items, versus;
      for (std::size_t k = 0; k < runs.size(); ++k) {
        const TrackRun& r = runs[k];
        items.push_back(run_json(seq, results[k]).text());
        if (baseline != nullptr && &r != baseline) {
          versus.push_back(JsonObject{}
                               .str("tracker", r.tracker)
                               .num("success_auc_minus_baseline", r.success_auc - baseline->success_auc)
                               .num("fps_ratio", baseline->fps > 0 ? r.fps / baseline->fps : NAN, 2)
                               .num("cpu_fps_ratio", baseline->cpu_fps > 0 ? r.cpu_fps / baseline->cpu_fps : NAN, 2)
                               .text());
        }
      }
      JsonObject o;
      o.str("sequence", seq.name).integer("frames", static_cast<long long>(seq.frames));
      if (!seq.degrade.empty()) o.str("degrade", seq.degrade.spec());
      o.add("runs", json_array(items));
      if (baseline != nullptr) o.str("baseline", baseline->tracker).add("versus_baseline", json_array(versus));
      std::cout << o.text() << "\n";
    }
  } else {
    std::cout << "sequence " << seq.name << ", " << seq.frames << " frames";
    if (!seq.degrade.empty()) std::cout << ", degraded: " << seq.degrade.spec();
    std::cout << "\n";
    std::cout << std::left << std::setw(18) << "tracker" << std::right << std::setw(12) << "success_auc"
              << std::setw(12) << "prec@20px" << std::setw(10) << "fps" << std::setw(10) << "cpu_fps"
              << std::setw(12) << "detections"
              << std::setw(8) << "lost" << std::setw(8) << "held" << "\n";
    for (const TrackRun& r : runs) {
      std::cout << std::left << std::setw(18) << r.tracker << std::right << std::fixed << std::setprecision(3)
                << std::setw(12) << r.success_auc << std::setw(12) << r.precision_20px << std::setprecision(1)
                << std::setw(10) << r.fps << std::setw(10) << r.cpu_fps << std::setw(12) << r.detections << std::setw(8) << r.lost_frames
                << std::setw(8) << r.held_frames << "\n";
    }
    if (args.tre) {
      std::string starts;
      for (const TrackRun& run : results.front().tre->runs) starts += (starts.empty() ? "" : ", ") + std::to_string(run.start_frame);
      print_robustness("TRE (" + std::to_string(results.front().tre->runs.size()) + " runs from frames " + starts +
                           " to the end; mean success AUC over the runs, and frame-weighted)",
                       results, false);
    }
    if (args.sre) {
      print_robustness("SRE (" + std::to_string(results.front().sre->runs.size()) +
                           " runs: first box shifted by -/+10 % in x and y, scaled by 0.9 / 1.1; runs in the order"
                           " (dx, dy, scale) = (-,-,0.9) (-,-,1.1) (-,+,0.9) ... (+,+,1.1))",
                       results, true);
    }
  }
  throw CLI::RuntimeError(0);
}

// ---- plot-success -------------------------------------------------------------------------------

struct PlotArgs {
  std::vector<std::string> inputs;
  std::string output;
  std::string protocol = "ope";
  PlotLayout layout;
};

void run_plot_success(const PlotArgs& args) {
  std::vector<PlotPanel> panels;
  for (const std::string& input : args.inputs) {
    std::ifstream in(input, std::ios::binary);
    if (!in) fail("cannot read " + input);
    std::stringstream text;
    text << in.rdbuf();
    const superion::Result<json::Value> document = json::parse(text.str());
    if (!document) fail(input + ": not valid JSON: " + document.error());
    if (superion::Status s = add_plot_runs(document.value(), args.protocol, panels); !s) {
      fail(input + ": not superion-eval track --json output: " + s.message());
    }
  }
  PlotLayout layout = args.layout;
  layout.protocol = args.protocol;
  const cv::Mat image = draw_success_plot(panels, layout);
  bool written = false;
  try {
    written = cv::imwrite(args.output, image);
  } catch (const cv::Exception& e) {
    fail("cannot write " + args.output + ": " + e.what());
  }
  if (!written) fail("cannot write " + args.output + " (an image extension such as .png, and a writable folder)");
  std::size_t curves = 0;
  for (const PlotPanel& p : panels) curves += p.curves.size();
  std::cout << "wrote " << args.output << " (" << image.cols << "x" << image.rows << ", " << panels.size()
            << " panel(s), " << curves << " curve(s))\n";
  throw CLI::RuntimeError(0);
}

// ---- homography ---------------------------------------------------------------------------------

struct HomographyArgs {
  std::string dataset;
  bool baseline = true;
  int repeat = 3;
  int threads = 1;
  bool keep_freed_memory = false;
  bool json = false;
};

struct PairResult {
  int index = 0;  // N of img1 -> imgN
  bool found = false;
  int inliers = 0;
  int matches = 0;
  double corner_error_px = std::numeric_limits<double>::quiet_NaN();
  double time_ms = 0.0;      // wall time (median of the repeats)
  double cpu_time_ms = 0.0;  // thread CPU time (median of the repeats)
};

fs::path find_image(const fs::path& dir, int n) {
  for (const char* ext : {".png", ".ppm", ".pgm", ".jpg", ".bmp"}) {
    const fs::path p = dir / ("img" + std::to_string(n) + ext);
    if (fs::exists(p)) return p;
  }
  return {};
}

// H1toNp as OpenCV XML/YAML (first matrix in the file) or as the original 3x3 text.
std::optional<cv::Matx33d> read_truth_homography(const fs::path& dir, int n) {
  const std::string stem = "H1to" + std::to_string(n) + "p";
  for (const char* ext : {".xml", ".yml", ".yaml"}) {
    const fs::path p = dir / (stem + ext);
    if (!fs::exists(p)) continue;
    try {
      cv::FileStorage fs_in(p.string(), cv::FileStorage::READ);
      cv::Mat H;
      const cv::FileNode root = fs_in.root();
      for (auto it = root.begin(); it != root.end() && H.empty(); ++it) (*it) >> H;
      if (H.rows == 3 && H.cols == 3) {
        H.convertTo(H, CV_64F);
        return cv::Matx33d(H);
      }
    } catch (const cv::Exception&) {
      return std::nullopt;
    }
  }
  std::ifstream text(dir / stem);
  cv::Matx33d H;
  for (int i = 0; i < 9; ++i) {
    if (!(text >> H.val[i])) return std::nullopt;
  }
  return H;
}

double corner_error(const cv::Matx33d& H_estimated, const cv::Matx33d& H_true, const cv::Size& size) {
  const vision::Quad corners = vision::box_corners({0.0, 0.0, double(size.width), double(size.height)});
  return vision::mean_corner_distance(vision::project(H_estimated, corners), vision::project(H_true, corners));
}

std::vector<std::string> pairs_json(const std::vector<PairResult>& pairs) {
  std::vector<std::string> items;
  for (const PairResult& p : pairs) {
    items.push_back(JsonObject{}
                        .str("pair", "1-" + std::to_string(p.index))
                        .boolean("found", p.found)
                        .integer("inliers", p.inliers)
                        .integer("matches", p.matches)
                        .num("corner_error_px", p.found ? p.corner_error_px : NAN, 3)
                        .num("time_ms", p.time_ms, 2)
                        .num("cpu_time_ms", p.cpu_time_ms, 2)
                        .text());
  }
  return items;
}

double median_time(const std::vector<PairResult>& pairs, bool cpu = false) {
  std::vector<double> t;
  for (const PairResult& p : pairs) t.push_back(cpu ? p.cpu_time_ms : p.time_ms);
  return median(t);
}

std::set<int> found_set(const std::vector<PairResult>& pairs) {
  std::set<int> s;
  for (const PairResult& p : pairs) {
    if (p.found) s.insert(p.index);
  }
  return s;
}

std::string pair_list(const std::set<int>& s) {
  std::vector<std::string> items;
  for (int n : s) items.push_back(json_string("1-" + std::to_string(n)));
  return json_array(items);
}

void print_pairs_table(const std::string& title, const std::vector<PairResult>& pairs) {
  std::cout << title << "\n"
            << std::left << std::setw(6) << "pair" << std::right << std::setw(7) << "found" << std::setw(9)
            << "inliers" << std::setw(9) << "matches" << std::setw(14) << "corner_err_px" << std::setw(11)
            << "time_ms" << std::setw(13) << "cpu_time_ms" << "\n";
  for (const PairResult& p : pairs) {
    std::cout << std::left << std::setw(6) << ("1-" + std::to_string(p.index)) << std::right << std::setw(7)
              << (p.found ? "yes" : "no") << std::setw(9) << p.inliers << std::setw(9) << p.matches << std::fixed
              << std::setprecision(2) << std::setw(14) << p.corner_error_px << std::setw(11) << p.time_ms
              << std::setw(13) << p.cpu_time_ms << "\n";
  }
  std::cout << "median time " << std::fixed << std::setprecision(2) << median_time(pairs) << " ms (cpu "
            << median_time(pairs, true) << " ms)\n";
}

void run_homography(const HomographyArgs& args) {
  cv::setNumThreads(args.threads);
  keep_freed_memory(args.keep_freed_memory);
  const fs::path dir{args.dataset};
  const fs::path model_path = find_image(dir, 1);
  if (model_path.empty()) fail("no img1 in " + dir.string());
  const cv::Mat model_image = cv::imread(model_path.string(), cv::IMREAD_UNCHANGED);
  if (model_image.empty()) fail("cannot decode " + model_path.string());

  // The model is the whole of img1, built once with the detector's defaults (not timed).
  const vision::DetectorConfig detector_config;
  vision::TargetModelConfig model_config;
  model_config.scale = detector_config.working_scale;
  const cv::Rect2d whole{0.0, 0.0, double(model_image.cols), double(model_image.rows)};
  superion::Result<vision::TargetModel> model = vision::build_target_model(model_image, whole, model_config);
  if (!model) fail("model: " + model.error());
  vision::Detector detector(detector_config);
  if (superion::Status s = detector.set_model(model.value()); !s) fail("model: " + s.message());
  std::optional<vision::BaselineDetector> plain;
  if (args.baseline) {
    plain.emplace(detector_config);
    if (superion::Status s = plain->set_model(model_image, whole); !s) fail("baseline model: " + s.message());
  }

  // One pair: the median time of `repeat` runs; the result of the last.
  auto evaluate = [&](auto& detector_under_test, const cv::Mat& frame, const cv::Matx33d& H_true, int n) {
    PairResult pair;
    pair.index = n;
    std::vector<double> times, cpu_times;
    for (int rep = 0; rep < args.repeat; ++rep) {
      const double cpu_start = thread_cpu_ms();
      const superion::Result<vision::DetectionResult> d = detector_under_test.detect(frame);
      cpu_times.push_back(thread_cpu_ms() - cpu_start);
      if (!d) fail("detect: " + d.error());
      times.push_back(d.value().time_ms);
      pair.found = d.value().found;
      pair.inliers = d.value().inliers;
      pair.matches = d.value().matches;
      pair.corner_error_px = corner_error(d.value().H_frame_model, H_true, model_image.size());
    }
    pair.time_ms = median(times);
    pair.cpu_time_ms = median(cpu_times);
    return pair;
  };

  std::vector<PairResult> ours, theirs;
  for (int n = 2;; ++n) {
    const fs::path image_path = find_image(dir, n);
    if (image_path.empty()) break;
    const std::optional<cv::Matx33d> H_true = read_truth_homography(dir, n);
    if (!H_true) fail("no readable ground-truth homography H1to" + std::to_string(n) + "p in " + dir.string());
    const cv::Mat frame = cv::imread(image_path.string(), cv::IMREAD_UNCHANGED);  // decoded before timing
    if (frame.empty()) fail("cannot decode " + image_path.string());
    ours.push_back(evaluate(detector, frame, *H_true, n));
    if (plain) theirs.push_back(evaluate(*plain, frame, *H_true, n));
  }
  if (ours.empty()) fail("no img2.. in " + dir.string());

  const double our_median = median_time(ours);
  const std::set<int> our_found = found_set(ours);
  const std::set<int> their_found = found_set(theirs);
  const bool covers_baseline = std::includes(our_found.begin(), our_found.end(), their_found.begin(), their_found.end());
  if (args.json) {
    JsonObject o;
    o.str("dataset", dir.lexically_normal().filename().string())
        .add("image_size", "[" + std::to_string(model_image.cols) + ", " + std::to_string(model_image.rows) + "]")
        .integer("threads", args.threads)
        .boolean("keep_freed_memory", args.keep_freed_memory)
        .integer("repeat", args.repeat)
        .integer("model_keypoints", model.value().quality.keypoints)
        .add("pairs", json_array(pairs_json(ours)))
        .num("median_time_ms", our_median, 2)
        .num("median_cpu_time_ms", median_time(ours, true), 2)
        .add("found_pairs", pair_list(our_found));
    if (plain) {
      const double their_median = median_time(theirs);
      o.add("baseline", JsonObject{}
                            .str("method", "full-resolution SIFT + FlannBasedMatcher + RANSAC")
                            .add("pairs", json_array(pairs_json(theirs)))
                            .num("median_time_ms", their_median, 2)
                            .num("median_cpu_time_ms", median_time(theirs, true), 2)
                            .add("found_pairs", pair_list(their_found))
                            .text())
          .num("speedup", their_median / our_median, 2)
          .num("cpu_speedup", median_time(theirs, true) / median_time(ours, true), 2)
          .boolean("finds_all_baseline_pairs", covers_baseline);
    }
    std::cout << o.text() << "\n";
  } else {
    print_pairs_table("detector (working scale " + std::to_string(detector_config.working_scale) + ")", ours);
    if (plain) {
      print_pairs_table("baseline: full-resolution SIFT + FlannBasedMatcher + RANSAC", theirs);
      std::cout << "speedup " << std::fixed << std::setprecision(2) << median_time(theirs) / our_median << "x (cpu "
                << median_time(theirs, true) / median_time(ours, true)
                << "x); finds every pair the baseline finds: " << (covers_baseline ? "yes" : "no") << "\n";
    }
  }
  throw CLI::RuntimeError(0);
}

}  // namespace

void add_vision_commands(CLI::App& app) {
  auto track_args = std::make_shared<TrackArgs>();
  CLI::App* track = app.add_subcommand("track", "OTB-style tracking scores on a sequence (DIR/img, ground truth)");
  track->add_option("--sequence", track_args->sequence, "sequence folder with img/ and groundtruth_rect.txt")
      ->required();
  track->add_option("--gt", track_args->groundtruth, "ground-truth file (default DIR/groundtruth_rect.txt)");
  track->add_option("--tracker", track_args->trackers,
                    "tracker(s), repeat or comma-separate: dat (DAT with bacf), dat-<tracker>, kcf, bacf (our KCF with the "
                    "background-aware filter), struck, opencv-kcf, opencv-csrt; DAT's KCF estimates the rotation: "
                    "+upright after dat, dat-kcf or dat-bacf turns that off, +rot after kcf or bacf turns it on")
      ->required();
  track->add_flag("--tre", track_args->tre,
                  "also OTB temporal robustness: runs from 0, 10 %, ..., 70 % of the sequence to its end (mean AUC)");
  track->add_flag("--sre", track_args->sre,
                  "also OTB spatial robustness: first box shifted -/+10 % in x and y, scaled 0.9 / 1.1 (8 runs, mean AUC)");
  track->add_option("--degrade", track_args->degrade,
                    "track a degraded copy made in memory: noise, blur, dark, jpeg, half, double (twice the resolution), "
                    "gray, occlude (8 of every 40 frames), reverse (played backwards), fast (every second frame), edge (cut so the target half leaves the "
                    "view), zoom (a steady zoom in, the target up to twice its size), rotate (a steady turn of the view, "
                    "up to 90 degrees), spin (a full turn of the view about the target), roll (that turn within the middle third); "
                    "comma-separate to chain");
  track->add_option("--baseline", track_args->baseline, "tracker the others are compared with (several trackers)");
  track->add_option("--boxes", track_args->boxes_dir,
                    "write each tracker's boxes of the plain run to DIR/<tracker>.txt (OTB format, 1-based x,y,w,h), and "
                    "the ground truth they were scored against to DIR/groundtruth_rect.txt");
  track->add_option("--max-frames", track_args->max_frames, "score at most N frames (0 = all)")->check(CLI::NonNegativeNumber);
  track->add_option("--threads", track_args->threads, "OpenCV threads (1 = one core)")->check(CLI::PositiveNumber);
  track->add_flag("--keep-freed-memory", track_args->keep_freed_memory,
                  "keep freed memory in the process (glibc mallopt), as a tuned real-time process would");
  track->add_flag("--json", track_args->json, "print one JSON object");
  track->callback([track_args] { run_track(*track_args); });

  auto plot_args = std::make_shared<PlotArgs>();
  CLI::App* plot = app.add_subcommand("plot-success", "OTB success plot (PNG) of track --json output: a panel per sequence");
  plot->add_option("--input", plot_args->inputs, "track --json output file(s); runs of one sequence share a panel")
      ->required()
      ->expected(1, -1);
  plot->add_option("--output", plot_args->output, "image to write (.png)")->required();
  plot->add_option("--protocol", plot_args->protocol, "ope (plain runs), tre or sre (needs track --tre / --sre)")
      ->check(CLI::IsMember({"ope", "tre", "sre"}));
  plot->add_option("--columns", plot_args->layout.columns, "panels per row")->check(CLI::PositiveNumber);
  plot->add_option("--panel-width", plot_args->layout.panel_width, "pixels")->check(CLI::Range(400, 4000));
  plot->add_option("--panel-height", plot_args->layout.panel_height, "pixels")->check(CLI::Range(240, 4000));
  plot->callback([plot_args] { run_plot_success(*plot_args); });

  auto homography_args = std::make_shared<HomographyArgs>();
  CLI::App* homography =
      app.add_subcommand("homography", "detection on an Oxford-style set (img1..imgN, H1toNp), img1 as the model");
  homography->add_option("--dataset", homography_args->dataset, "folder with img1..imgN and H1to2p..")->required();
  homography->add_option("--repeat", homography_args->repeat, "timed runs per pair (median)")->check(CLI::PositiveNumber);
  homography->add_option("--threads", homography_args->threads, "OpenCV threads (1 = one core)")
      ->check(CLI::PositiveNumber);
  homography->add_flag("!--no-baseline", homography_args->baseline, "skip the full-resolution OpenCV baseline");
  homography->add_flag("--keep-freed-memory", homography_args->keep_freed_memory,
                       "keep freed memory in the process (glibc mallopt), as a tuned real-time process would");
  homography->add_flag("--json", homography_args->json, "print one JSON object");
  homography->callback([homography_args] { run_homography(*homography_args); });
}

}  // namespace superion::eval
