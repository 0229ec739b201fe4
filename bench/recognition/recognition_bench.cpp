// Benchmarks of engine/recognition, single-threaded. The registration is compared with stock
// pcl::IterativeClosestPoint on the same inputs in the same run, from the same six starts (1.5 to
// 2.5 cm and 3 to 5 degrees off the truth); each reports the time of one registration and the
// median and worst error over the starts:
//   icp/pcl/<case>       PCL ICP, correspondences up to 3 cm: the whole model, the whole scene
//                        (its kd-tree built inside align());
//   icp/pcl_fine/<case>  the same with correspondences up to 1 cm (PCL's most precise setting);
//   icp/own/<case>       the tracker's registration (crop, voxel grid, kd-tree, visible model
//                        subset, point-to-plane ICP with its correspondence schedule);
//   icp/own_full/<case>  the own ICP on the same whole model and whole scene as PCL.
// Cases: "milk" (milk.pcd, 13,704 points, in its 640x480 scene; the truth is the identity since
// the model is cut from the scene) and "synthetic" (the bucket's visible points in a generated
// 640x480 scene with its true pose). After the runs a summary gives the speed-ups, the error
// each method reached, and the tracking-step and detection times against their targets: one
// "summary" object inside the JSON with --benchmark_format=json, a table otherwise.
// PCL's ICP instantiates Eigen's Umeyama, whose SSE loads (xmmintrin.h) GCC 12 flags with a false
// -Warray-bounds; the warning is about those system headers, so it is silenced for this file
// before any of them is read.
#pragma GCC diagnostic ignored "-Warray-bounds"
#include <benchmark/benchmark.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>
#include <pcl/registration/icp.h>

#include <algorithm>
#include <cstdio>
#include <functional>
#include <iostream>
#include <map>
#include <memory>
#include <sstream>
#include <string>
#include <string_view>
#include <vector>

#include "data_dir.h"
#include "superion/recognition/cloud_io.h"
#include "superion/recognition/detector.h"
#include "superion/recognition/model_library.h"
#include "superion/recognition/pose_error.h"
#include "superion/recognition/synthetic_scene.h"
#include "superion/recognition/tracker.h"
#include "superion/recognition/visibility.h"

namespace {

using namespace superion::recognition;

constexpr double kPi = 3.14159265358979323846;
constexpr double kTrackingTargetMs = 15.0;
constexpr double kDetectionTargetMs = 300.0;
constexpr double kSpeedupTarget = 10.0;

// The starts: a pose from the previous frame, or from a coarse detection.
std::vector<Eigen::Isometry3d> perturbations() {
  const struct {
    double angle_deg;
    Eigen::Vector3d axis, shift_m;
  } starts[] = {{4.0, {0.3, -0.5, 0.8}, {0.015, -0.015, 0.012}}, {3.0, {1.0, 0.2, 0.0}, {-0.02, 0.005, 0.01}},
                {5.0, {0.0, 0.3, 1.0}, {0.01, 0.02, -0.008}},     {3.5, {-0.6, 0.8, 0.2}, {-0.012, -0.018, -0.01}},
                {4.5, {0.5, 0.5, -0.7}, {0.022, 0.004, 0.006}},   {3.0, {-0.2, -1.0, 0.4}, {0.0, -0.012, 0.021}}};
  std::vector<Eigen::Isometry3d> out;
  for (const auto& s : starts) {
    Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
    T.linear() = Eigen::AngleAxisd(s.angle_deg * kPi / 180.0, s.axis.normalized()).toRotationMatrix();
    T.translation() = s.shift_m;
    out.push_back(T);
  }
  return out;
}

// One registration problem, shared by the PCL and own benchmarks.
struct IcpCase {
  std::string name;
  std::shared_ptr<const TargetModel> model;   // what the own registration knows of the target
  pcl::PointCloud<pcl::PointXYZ>::Ptr source;  // what PCL gets: the model's points
  pcl::PointCloud<pcl::PointXYZ>::Ptr target;  // the scene's finite points
  std::shared_ptr<InputCloud> scene;           // the organised scene
  Eigen::Isometry3d truth = Eigen::Isometry3d::Identity();
  std::vector<Eigen::Isometry3d> starts;  // truth * perturbation
  Symmetry symmetry;
};

pcl::PointCloud<pcl::PointXYZ>::Ptr pcl_cloud(const Points3f& points) {
  auto c = std::make_shared<pcl::PointCloud<pcl::PointXYZ>>();
  for (const auto& p : points) c->push_back(pcl::PointXYZ(p.x(), p.y(), p.z()));
  return c;
}

std::unique_ptr<IcpCase> milk_case() {
  const auto root = superion::testing::data_dir();
  if (!root) return nullptr;
  const auto model_cloud = load_cloud(*root / "pcl/milk.pcd");
  const auto scene = load_cloud(*root / "pcl/milk_cartoon_all_small_clorox.pcd");
  if (!model_cloud || !scene) return nullptr;
  auto c = std::make_unique<IcpCase>();
  c->name = "milk";
  ModelInfo info;
  info.id = "milk";
  info.surface = ModelSurface::view;
  const Points3f points = cloud_points(*model_cloud.value());
  c->model = std::make_shared<const TargetModel>(TargetModel::create(info, points).value());
  c->source = pcl_cloud(points);
  c->scene = scene.value();
  c->target = pcl_cloud(cloud_points(*c->scene));
  for (const auto& P : perturbations()) c->starts.push_back(c->truth * P);
  return c;
}

std::unique_ptr<IcpCase> synthetic_case() {
  const auto library = ModelLibrary::load(std::filesystem::path(SUPERION_SOURCE_DIR) / "models");
  if (!library) return nullptr;
  auto c = std::make_unique<IcpCase>();
  c->name = "synthetic";
  c->model = library.value().find("waterwheel_bucket");
  const auto scene = generate_scene(*c->model, SceneConfig{}, 4242);
  if (!scene) return nullptr;
  c->scene = scene.value().cloud;
  c->truth = scene.value().T_sensor_model;
  for (const auto& P : perturbations()) c->starts.push_back(c->truth * P);
  // PCL gets the model's visible points at full density, in the model frame.
  const auto visible = visible_points(*c->model, c->truth, VisibilityConfig{}, c->model->points().size());
  c->source = pcl_cloud(model_subset(*c->model, visible).points);
  c->target = pcl_cloud(cloud_points(*c->scene));
  return c;
}

// Stock PCL ICP, with its iteration count made readable.
class PclIcp : public pcl::IterativeClosestPoint<pcl::PointXYZ, pcl::PointXYZ> {
 public:
  [[nodiscard]] int iterations() const { return nr_iterations_; }
};

// Median and worst error over the starts; time per registration (a benchmark iteration runs all).
void report(benchmark::State& state, const IcpCase& c, const std::vector<Eigen::Isometry3d>& results) {
  std::vector<double> mm;
  std::vector<double> deg;
  for (const auto& T : results) {
    const PoseError e = pose_error(T, c.truth, c.symmetry);
    mm.push_back(e.translation_m * 1000.0);
    deg.push_back(e.rotation_deg);
  }
  std::sort(mm.begin(), mm.end());
  std::sort(deg.begin(), deg.end());
  state.counters["error_mm"] = mm[mm.size() / 2];
  state.counters["error_deg"] = deg[deg.size() / 2];
  state.counters["error_mm_max"] = mm.back();
  state.counters["error_deg_max"] = deg.back();
  state.counters["starts"] = static_cast<double>(results.size());
}

void pcl_icp(benchmark::State& state, const IcpCase& c, double max_correspondence_m) {
  std::vector<Eigen::Isometry3d> results;
  int iterations = 0;
  for (auto _ : state) {
    results.clear();
    for (const auto& start : c.starts) {
      // Everything from the raw clouds: PCL builds the target's kd-tree inside align().
      PclIcp icp;
      icp.setInputSource(c.source);
      icp.setInputTarget(c.target);
      icp.setMaxCorrespondenceDistance(max_correspondence_m);
      icp.setMaximumIterations(100);
      icp.setTransformationEpsilon(1e-10);
      icp.setEuclideanFitnessEpsilon(1e-12);
      pcl::PointCloud<pcl::PointXYZ> aligned;
      icp.align(aligned, start.matrix().cast<float>());
      Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
      T.matrix() = icp.getFinalTransformation().cast<double>();
      T.linear() = Eigen::Quaterniond(T.rotation()).normalized().toRotationMatrix();
      results.push_back(T);
      iterations = std::max(iterations, icp.iterations());
    }
  }
  report(state, c, results);
  state.counters["source_points"] = static_cast<double>(c.source->size());
  state.counters["target_points"] = static_cast<double>(c.target->size());
  state.counters["iterations_max"] = iterations;
}

void own_registration(benchmark::State& state, const IcpCase& c) {
  const RecognizerConfig config;
  const Tracker tracker(c.model, config);
  std::vector<Eigen::Isometry3d> results;
  std::size_t scene_points = 0;
  for (auto _ : state) {
    results.clear();
    for (const auto& start : c.starts) {
      const TrackStep step = tracker.track(*c.scene, start);
      results.push_back(step.T_sensor_model);
      scene_points = step.scene_points;
    }
  }
  report(state, c, results);
  state.counters["source_points"] = static_cast<double>(std::min(c.model->points().size(), config.tracking.model_points));
  state.counters["target_points"] = static_cast<double>(scene_points);
}

void own_full(benchmark::State& state, const IcpCase& c) {
  // The same whole source and whole target as PCL; only the ICP differs.
  Points3f source;
  Normals3f normals;
  if (c.model->info().surface == ModelSurface::view) {
    source = c.model->points();
    normals = c.model->normals();
  } else {
    const auto subset = model_subset(*c.model, visible_points(*c.model, c.truth, VisibilityConfig{}, c.model->points().size()));
    source = subset.points;
    normals = subset.normals;
  }
  const Points3f target = cloud_points(*c.scene);
  IcpConfig config = TrackingConfig::default_tracking_icp();
  config.max_iterations = 60;
  std::vector<Eigen::Isometry3d> results;
  int iterations = 0;
  for (auto _ : state) {
    results.clear();
    for (const auto& start : c.starts) {
      const RegistrationTarget t(target);  // kd-tree of the whole scene, as PCL builds it
      const RegistrationResult r = align_icp(source, normals, t, start, config);
      results.push_back(r.T_target_source);
      iterations = std::max(iterations, r.iterations);
    }
  }
  report(state, c, results);
  state.counters["source_points"] = static_cast<double>(source.size());
  state.counters["target_points"] = static_cast<double>(target.size());
  state.counters["iterations_max"] = iterations;
}

// A tracking step: frame 1 of a sequence from the pose found in frame 0.
struct TrackingCase {
  std::shared_ptr<const TargetModel> model;
  RecognizerConfig config;
  std::shared_ptr<InputCloud> cloud;
  Eigen::Isometry3d previous = Eigen::Isometry3d::Identity();
  Eigen::Isometry3d truth = Eigen::Isometry3d::Identity();
};

void tracking_step(benchmark::State& state, const TrackingCase& c) {
  const Tracker tracker(c.model, c.config);
  TrackStep step;
  for (auto _ : state) {
    step = tracker.track(*c.cloud, c.previous);
    benchmark::DoNotOptimize(step.ok);
  }
  const PoseError e = pose_error(step.T_sensor_model, c.truth, c.model->info().symmetry);
  state.counters["error_mm"] = e.translation_m * 1000.0;
  state.counters["error_deg"] = e.rotation_deg;
  state.counters["accepted"] = step.ok ? 1 : 0;
  state.counters["scene_points"] = static_cast<double>(step.scene_points);
}

struct DetectionCase {
  std::shared_ptr<const TargetModel> model;
  SyntheticScene scene;
};

void detection(benchmark::State& state, const DetectionCase& c) {
  RecognizerConfig config;
  config.T_robot_sensor = c.scene.T_robot_sensor;
  const Detector detector(c.model, config);
  Detection d;
  for (auto _ : state) {
    d = detector.detect(*c.scene.cloud, config.T_robot_sensor).value();
    benchmark::DoNotOptimize(d.found);
  }
  const PoseError e = pose_error(d.T_sensor_model, c.scene.T_sensor_model, c.model->info().symmetry);
  state.counters["found"] = d.found ? 1 : 0;
  state.counters["error_mm"] = e.translation_m * 1000.0;
  state.counters["error_deg"] = e.rotation_deg;
  for (const auto& s : d.times.stages) state.counters[s.name + "_ms"] = s.ms;
}

void preprocess_cloud(benchmark::State& state, const DetectionCase& c) {
  for (auto _ : state) benchmark::DoNotOptimize(preprocess(*c.scene.cloud, PreprocessConfig{}));
}

// Keeps what the summary needs and passes everything on to the display reporter.
class SummaryReporter : public benchmark::BenchmarkReporter {
 public:
  SummaryReporter(std::unique_ptr<benchmark::BenchmarkReporter> display, bool json)
      : display_(std::move(display)), json_(json) {}

  bool ReportContext(const Context& context) override { return display_->ReportContext(context); }
  void ReportRuns(const std::vector<Run>& runs) override {
    for (const auto& r : runs) {
      if (r.error_occurred || r.run_type != Run::RT_Iteration || r.iterations == 0) continue;
      Result& out = results_[r.run_name.function_name];
      out.ms = 1000.0 * r.real_accumulated_time / static_cast<double>(r.iterations);
      for (const auto& [name, counter] : r.counters) out.counters[name] = counter.value;
    }
    display_->ReportRuns(runs);
  }
  void Finalize() override {
    const std::string summary = summary_json();
    if (json_) {
      // The JSON reporter's Finalize only closes the list and the object: close them here with
      // the summary added as a last key.
      display_->GetOutputStream() << "\n  ],\n  \"summary\": " << summary << "\n}\n";
    } else {
      display_->Finalize();
      std::cout << "\nsummary: " << summary << "\n";
    }
  }

 private:
  struct Result {
    double ms = 0.0;  // of one benchmark iteration
    std::map<std::string, double> counters;
    // Of one registration: an ICP benchmark iteration runs every start.
    [[nodiscard]] double per_start() const {
      const auto it = counters.find("starts");
      return it == counters.end() ? ms : ms / it->second;
    }
  };

  [[nodiscard]] const Result* find(const std::string& name) const {
    const auto it = results_.find(name);
    return it == results_.end() ? nullptr : &it->second;
  }

  static std::string number(double v) {
    std::ostringstream os;
    os << v;
    return os.str();
  }

  [[nodiscard]] std::string summary_json() const {
    std::string out = "{";
    bool first = true;
    const auto add = [&](const std::string& key, const std::string& value) {
      out += (first ? "" : ", ") + ("\"" + key + "\": ") + value;
      first = false;
    };
    bool all_met = true;
    for (const std::string c : {"milk", "synthetic"}) {
      const Result* own = find("icp/own/" + c);
      const Result* full = find("icp/own_full/" + c);
      if (own == nullptr) continue;
      std::string entry = "{\"own_ms\": " + number(own->per_start()) + ", \"own_error_mm\": " + number(own->counters.at("error_mm")) +
                          ", \"own_error_deg\": " + number(own->counters.at("error_deg"));
      if (full != nullptr) {
        entry += ", \"own_full_ms\": " + number(full->per_start()) + ", \"own_full_error_mm\": " +
                 number(full->counters.at("error_mm")) + ", \"own_full_error_deg\": " + number(full->counters.at("error_deg"));
      }
      for (const std::string variant : {"pcl", "pcl_fine"}) {
        const Result* pcl = find("icp/" + variant + "/" + c);
        if (pcl == nullptr) continue;
        const double speedup = pcl->per_start() / own->per_start();
        all_met = all_met && speedup >= kSpeedupTarget;
        entry += ", \"" + variant + "_ms\": " + number(pcl->per_start()) + ", \"" + variant +
                 "_error_mm\": " + number(pcl->counters.at("error_mm")) + ", \"" + variant +
                 "_error_deg\": " + number(pcl->counters.at("error_deg")) + ", \"speedup_vs_" + variant +
                 "\": " + number(speedup);
        if (full != nullptr) entry += ", \"full_speedup_vs_" + variant + "\": " + number(pcl->per_start() / full->per_start());
      }
      add("icp_" + c, entry + "}");
    }
    double track_max = 0.0;
    double detect_max = 0.0;
    double detect_sum = 0.0;
    int detect_n = 0;
    for (const auto& [name, r] : results_) {
      if (name.rfind("tracking_step/", 0) == 0) track_max = std::max(track_max, r.ms);
      if (name.rfind("detection/", 0) == 0) {
        detect_max = std::max(detect_max, r.ms);
        detect_sum += r.ms;
        ++detect_n;
      }
    }
    if (track_max > 0.0) {
      add("tracking_step_ms_max", number(track_max));
      all_met = all_met && track_max <= kTrackingTargetMs;
    }
    if (detect_n > 0) {
      add("detection_ms_max", number(detect_max));
      add("detection_ms_mean", number(detect_sum / detect_n));
      all_met = all_met && detect_max <= kDetectionTargetMs;
    }
    add("targets", "{\"icp_speedup_min\": " + number(kSpeedupTarget) + ", \"tracking_step_ms_max\": " +
                       number(kTrackingTargetMs) + ", \"detection_ms_max\": " + number(kDetectionTargetMs) + "}");
    add("all_targets_met", all_met ? "true" : "false");
    return out + "}";
  }

  std::unique_ptr<benchmark::BenchmarkReporter> display_;
  bool json_;
  std::map<std::string, Result> results_;
};

}  // namespace

int main(int argc, char** argv) {
  bool json = false;
  for (int i = 1; i < argc; ++i) json = json || std::string_view(argv[i]) == "--benchmark_format=json";
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;

  // The data, made once here and handed to the benchmarks.
  std::vector<std::unique_ptr<IcpCase>> icp_cases;
  if (auto m = milk_case()) icp_cases.push_back(std::move(m));
  if (auto s = synthetic_case()) icp_cases.push_back(std::move(s));
  for (const auto& c : icp_cases) {
    const IcpCase* p = c.get();
    benchmark::RegisterBenchmark(("icp/pcl/" + c->name).c_str(), [p](benchmark::State& s) { pcl_icp(s, *p, 0.03); })
        ->Unit(benchmark::kMillisecond)->Iterations(1)->UseRealTime();
    benchmark::RegisterBenchmark(("icp/pcl_fine/" + c->name).c_str(), [p](benchmark::State& s) { pcl_icp(s, *p, 0.01); })
        ->Unit(benchmark::kMillisecond)->Iterations(1)->UseRealTime();
    benchmark::RegisterBenchmark(("icp/own/" + c->name).c_str(), [p](benchmark::State& s) { own_registration(s, *p); })
        ->Unit(benchmark::kMillisecond)->UseRealTime();
    benchmark::RegisterBenchmark(("icp/own_full/" + c->name).c_str(), [p](benchmark::State& s) { own_full(s, *p); })
        ->Unit(benchmark::kMillisecond)->UseRealTime();
  }

  const auto library = ModelLibrary::load(std::filesystem::path(SUPERION_SOURCE_DIR) / "models");
  if (!library) {
    std::cerr << library.error() << "\n";
    return 1;
  }
  std::vector<std::unique_ptr<TrackingCase>> tracking_cases;
  std::vector<std::unique_ptr<DetectionCase>> detection_cases;
  std::uint64_t seed = 777;
  for (const auto& id : library.value().ids()) {
    const auto model = library.value().find(id);
    SequenceConfig two;
    two.frames = 2;
    const auto frames = generate_sequence(*model, SceneConfig{}, two, seed++);
    if (frames) {
      auto t = std::make_unique<TrackingCase>();
      t->model = model;
      t->config.T_robot_sensor = frames.value()[0].T_robot_sensor;
      const auto found = Detector(model, t->config).detect(*frames.value()[0].cloud, t->config.T_robot_sensor);
      t->previous = found ? found.value().T_sensor_model : frames.value()[0].T_sensor_model;
      t->cloud = frames.value()[1].cloud;
      t->truth = frames.value()[1].T_sensor_model;
      const TrackingCase* p = t.get();
      benchmark::RegisterBenchmark(("tracking_step/640x480/" + id).c_str(), [p](benchmark::State& s) { tracking_step(s, *p); })
          ->Unit(benchmark::kMillisecond)->UseRealTime();
      tracking_cases.push_back(std::move(t));
    }
    for (const SeabedKind kind : {SeabedKind::flat, SeabedKind::rough}) {
      SceneConfig config;
      config.seabed = kind;
      auto scene = generate_scene(*model, config, seed++);
      if (!scene) continue;
      auto d = std::make_unique<DetectionCase>();
      d->model = model;
      d->scene = std::move(scene).value();
      const DetectionCase* p = d.get();
      const std::string name = "detection/640x480/" + id + (kind == SeabedKind::flat ? "/flat" : "/rough");
      benchmark::RegisterBenchmark(name.c_str(), [p](benchmark::State& s) { detection(s, *p); })
          ->Unit(benchmark::kMillisecond)->UseRealTime();
      if (detection_cases.empty()) {
        benchmark::RegisterBenchmark("preprocess/640x480", [p](benchmark::State& s) { preprocess_cloud(s, *p); })
            ->Unit(benchmark::kMillisecond)->UseRealTime();
      }
      detection_cases.push_back(std::move(d));
    }
  }

  std::unique_ptr<benchmark::BenchmarkReporter> display;
  if (json) {
    display = std::make_unique<benchmark::JSONReporter>();
  } else {
    display = std::make_unique<benchmark::ConsoleReporter>();
  }
  SummaryReporter reporter(std::move(display), json);
  benchmark::RunSpecifiedBenchmarks(&reporter);
  benchmark::Shutdown();
  return 0;
}
