// The recognition evaluators of superion-eval (docs/recognition.md):
//   recognition      one cloud: detect the model, report the pose, its error against a truth, and
//                    the time of every stage;
//   recognition-seq  a folder of clouds in name order, through the Recognizer state machine:
//                    per-frame mode and time, failures, losses and re-detections.
// A scene's truth and frames come from flags or, when they are absent, from the YAML written
// beside the cloud by `superion-recognition-data scenes` (same stem).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <memory>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "eval_commands.h"
#include "superion/recognition/cloud_io.h"
#include "superion/recognition/detector.h"
#include "superion/recognition/model_library.h"
#include "superion/recognition/pose_error.h"
#include "superion/recognition/recognizer.h"
#include "superion/recognition/rectify.h"
#include "superion/recognition/scene_io.h"

namespace superion::eval {

namespace {

namespace rec = superion::recognition;

// Exit codes: 0 found (within tolerance when a truth is known), 1 not found or outside it,
// 2 the input could not be used.
constexpr int kFound = 0;
constexpr int kNotFound = 1;
constexpr int kBadInput = 2;

// Plain JSON text: numbers (non-finite as null), strings, arrays.
std::string number(double v) {
  if (!std::isfinite(v)) return "null";
  std::ostringstream os;
  os << std::setprecision(10) << v;
  return os.str();
}

std::string quoted(const std::string& s) {
  std::string out = "\"";
  for (const char c : s) {
    if (c == '"' || c == '\\') {
      out += '\\';
      out += c;
    } else if (static_cast<unsigned char>(c) < 0x20) {
      char buf[8];
      std::snprintf(buf, sizeof buf, "\\u%04x", c);
      out += buf;
    } else {
      out += c;
    }
  }
  return out + "\"";
}

std::string matrix_json(const Eigen::Isometry3d& T) {
  std::string out = "[";
  const auto v = rec::row_major(T);
  for (std::size_t i = 0; i < v.size(); ++i) out += (i == 0 ? "" : ", ") + number(v[i]);
  return out + "]";
}

std::string times_json(const rec::StageTimes& t) {
  std::string out = "{\"total\": " + number(t.total_ms);
  for (const auto& s : t.stages) out += ", " + quoted(s.name) + ": " + number(s.ms);
  return out + "}";
}

Eigen::Isometry3d parse_matrix(const std::string& text, const std::string& flag) {
  std::istringstream in(text);
  std::vector<double> v;
  double x = 0.0;
  while (in >> x) v.push_back(x);
  if (!in.eof()) throw CLI::ValidationError(flag, "expected 16 numbers, got '" + text + "'");
  const auto T = rec::isometry_from_row_major(v);
  if (!T) throw CLI::ValidationError(flag, T.error());
  return T.value();
}

struct Common {
  std::string model;
  std::filesystem::path models_dir = rec::default_models_dir();
  std::filesystem::path config;
  std::string T_robot_sensor;  // 16 numbers, "auto", or empty
  bool json = false;
  bool print_config = false;
};

void add_common(CLI::App* cmd, Common& c) {
  cmd->add_option("--model", c.model, "model YAML, PCD or PLY file, or a model id of the library")->required();
  cmd->add_option("--models", c.models_dir, "model library folder (for a model id)");
  cmd->add_option("--config", c.config, "recognition configuration YAML (docs/recognition.md)");
  cmd->add_option("--T-robot-sensor", c.T_robot_sensor,
                  "sensor mount, 16 numbers row-major, or 'auto' to level the cloud's largest plane");
  cmd->add_flag("--json", c.json, "print one JSON object");
  cmd->add_flag("--print-config", c.print_config, "print the effective configuration (YAML) first");
}

void print_config_if_asked(const Common& c, const rec::RecognizerConfig& config) {
  if (c.print_config) std::cout << rec::recognizer_config_yaml(config) << (c.json ? "" : "\n");
}

superion::Result<std::shared_ptr<const rec::TargetModel>> load_target(const Common& c) {
  std::filesystem::path path = c.model;
  if (!std::filesystem::exists(path)) path = c.models_dir / (c.model + ".yaml");
  auto model = rec::load_model(path);
  if (!model) return superion::Result<std::shared_ptr<const rec::TargetModel>>::error(model.error());
  return std::shared_ptr<const rec::TargetModel>(std::make_shared<rec::TargetModel>(std::move(model).value()));
}

rec::RecognizerConfig load_config(const Common& c) {
  if (c.config.empty()) return rec::RecognizerConfig{};
  try {
    return rec::load_recognizer_config(c.config);
  } catch (const std::invalid_argument& e) {
    throw CLI::ValidationError("--config", e.what());
  }
}

// The mount: the flag, else the scene's YAML, else identity; "auto" levels the cloud.
superion::Result<Eigen::Isometry3d> mount_for(const std::string& flag, const std::optional<rec::SceneInfo>& info,
                                         const rec::InputCloud& cloud) {
  if (flag == "auto") return rec::estimate_T_robot_sensor(rec::cloud_points(cloud));
  if (!flag.empty()) return parse_matrix(flag, "--T-robot-sensor");
  if (info && info->T_robot_sensor) return *info->T_robot_sensor;
  return Eigen::Isometry3d(Eigen::Isometry3d::Identity());
}

std::optional<rec::SceneInfo> sidecar_of(const std::filesystem::path& cloud_path) {
  const auto path = rec::scene_info_path(cloud_path);
  if (!std::filesystem::exists(path)) return std::nullopt;
  auto info = rec::load_scene_info(path);
  if (!info) throw CLI::ValidationError("scene", info.error());
  return info.value();
}

int fail(bool json, const std::string& what) {
  if (json) {
    std::cout << "{\"found\": false, \"error\": " << quoted(what) << "}\n";
  } else {
    std::cerr << "superion-eval: " << what << "\n";
  }
  return kBadInput;
}

// ---- recognition: one cloud ----

struct SingleOptions {
  Common common;
  std::filesystem::path scene;
  std::string gt_pose;
  double max_error_mm = 10.0;
  double max_error_deg = 3.0;
};

int run_single(const SingleOptions& o) {
  const bool json = o.common.json;
  const auto model = load_target(o.common);
  if (!model) return fail(json, model.error());
  rec::RecognizerConfig config = load_config(o.common);
  const auto cloud = rec::load_cloud(o.scene);
  if (!cloud) return fail(json, cloud.error());
  const auto info = sidecar_of(o.scene);
  const auto mount = mount_for(o.common.T_robot_sensor, info, *cloud.value());
  if (!mount) return fail(json, mount.error());
  config.T_robot_sensor = mount.value();
  std::optional<Eigen::Isometry3d> truth;
  std::string truth_source = "none";
  if (!o.gt_pose.empty()) {
    truth = parse_matrix(o.gt_pose, "--gt-pose");
    truth_source = "flag";
  } else if (info && info->T_sensor_model) {
    truth = info->T_sensor_model;
    truth_source = "scene yaml";
  }

  config.validate();
  print_config_if_asked(o.common, config);
  const rec::Detector detector(model.value(), config);
  const auto detection = detector.detect(*cloud.value(), config.T_robot_sensor);
  if (!detection) return fail(json, o.scene.string() + ": " + detection.error());
  const rec::Detection& d = detection.value();
  std::optional<rec::PoseError> error;
  if (truth) error = rec::pose_error(d.T_sensor_model, *truth, model.value()->info().symmetry);
  const bool within = !error || (error->translation_m * 1000.0 <= o.max_error_mm && error->rotation_deg <= o.max_error_deg);
  const int code = d.found && within ? kFound : kNotFound;
  const rec::CloudShape shape = rec::cloud_shape(*cloud.value());

  if (json) {
    std::cout << "{\"model\": " << quoted(model.value()->id()) << ", \"scene\": " << quoted(o.scene.string())
              << ", \"points\": " << shape.points << ", \"width\": " << shape.width << ", \"height\": " << shape.height
              << ", \"found\": " << (d.found ? "true" : "false") << ", \"T_scene_model\": " << matrix_json(d.T_sensor_model)
              << ", \"fitness_m\": " << number(d.registration.fitness_m)
              << ", \"inlier_ratio\": " << number(d.registration.inlier_ratio)
              << ", \"translation_error_mm\": " << (error ? number(error->translation_m * 1000.0) : "null")
              << ", \"rotation_error_deg\": " << (error ? number(error->rotation_deg) : "null")
              << ", \"truth\": " << quoted(truth_source) << ", \"within_tolerance\": " << (within ? "true" : "false")
              << ", \"seabed\": {\"found\": " << (d.seabed.found ? "true" : "false")
              << ", \"inlier_fraction\": " << number(d.seabed.inlier_fraction) << ", \"tilt_deg\": " << number(d.seabed.tilt_deg)
              << ", \"normal_sensor\": " << (d.seabed.found ? "[" + number(d.seabed_sensor.normal.x()) + ", " +
                                                       number(d.seabed_sensor.normal.y()) + ", " +
                                                       number(d.seabed_sensor.normal.z()) + "]"
                                                 : std::string("null"))
              << ", \"offset_m\": " << (d.seabed.found ? number(d.seabed_sensor.offset_m) : std::string("null"))
              << "}, \"plane_removed\": " << (d.plane_removed ? "true" : "false") << ", \"passes\": " << d.passes
              << ", \"scene_points\": " << d.scene_points << ", \"slices\": " << d.slices
              << ", \"candidates\": " << d.candidates << ", \"hypotheses\": " << d.hypotheses
              << ", \"reason\": " << quoted(d.reason) << ", \"time_ms\": " << times_json(d.times) << "}\n";
  } else {
    std::cout << model.value()->id() << " in " << o.scene.string() << ": " << (d.found ? "found" : "not found");
    if (!d.found) std::cout << " (" << d.reason << ")";
    std::cout << "\n  fitness " << d.registration.fitness_m * 1000.0 << " mm RMS, inlier ratio " << d.registration.inlier_ratio
              << "\n  T_scene_model " << matrix_json(d.T_sensor_model) << "\n";
    if (error) {
      std::cout << "  error " << error->translation_m * 1000.0 << " mm, " << error->rotation_deg << " deg (truth from "
                << truth_source << ")\n";
    }
    std::cout << "  time " << d.times.total_ms << " ms:";
    for (const auto& s : d.times.stages) std::cout << " " << s.name << " " << s.ms;
    std::cout << "\n";
  }
  return code;
}

// ---- recognition-seq: a folder of clouds ----

struct SequenceOptions {
  Common common;
  std::filesystem::path scenes;
  double max_error_mm = 10.0;
  double max_error_deg = 3.0;
};

struct FrameRecord {
  std::string file;
  rec::RecognitionResult result;
  std::optional<rec::PoseError> error;
  bool truth_visible = false;
};

double mean_of(const std::vector<double>& v) {
  if (v.empty()) return std::nan("");
  double s = 0.0;
  for (const double x : v) s += x;
  return s / static_cast<double>(v.size());
}

double max_of(const std::vector<double>& v) { return v.empty() ? std::nan("") : *std::max_element(v.begin(), v.end()); }

int run_sequence(const SequenceOptions& o) {
  const bool json = o.common.json;
  const auto model = load_target(o.common);
  if (!model) return fail(json, model.error());
  std::vector<std::filesystem::path> files;
  std::error_code ec;
  for (const auto& e : std::filesystem::directory_iterator(o.scenes, ec)) {
    const auto ext = e.path().extension();
    if (ext == ".pcd" || ext == ".ply") files.push_back(e.path());
  }
  if (ec || files.empty()) return fail(json, "no .pcd or .ply clouds in " + o.scenes.string());
  std::sort(files.begin(), files.end());

  rec::RecognizerConfig config = load_config(o.common);
  std::unique_ptr<rec::Recognizer> recognizer;
  std::vector<FrameRecord> frames;
  for (const auto& file : files) {
    const auto cloud = rec::load_cloud(file);
    if (!cloud) return fail(json, cloud.error());
    const auto info = sidecar_of(file);
    if (!recognizer) {  // the mount is fixed: taken from the first frame
      const auto mount = mount_for(o.common.T_robot_sensor, info, *cloud.value());
      if (!mount) return fail(json, mount.error());
      config.T_robot_sensor = mount.value();
      print_config_if_asked(o.common, config);
      recognizer = std::make_unique<rec::Recognizer>(model.value(), config);
    }
    FrameRecord f;
    f.file = file.filename().string();
    const std::optional<Eigen::Isometry3d> nav = info ? info->T_world_robot : std::nullopt;
    f.result = recognizer->process(*cloud.value(), nav);
    if (info && info->T_sensor_model) {
      f.truth_visible = true;
      if (f.result.new_pose) f.error = rec::pose_error(f.result.T_sensor_model, *info->T_sensor_model, model.value()->info().symmetry);
    }
    frames.push_back(std::move(f));
  }

  // Summary: detections run and found, tracking steps, failures, losses.
  std::vector<double> detect_ms;
  std::vector<double> track_ms;
  int detections_found = 0;
  int tracking_ok = 0;
  int failures = 0;
  int losses = 0;
  int accurate = 0;
  int with_pose_and_truth = 0;
  for (std::size_t k = 0; k < frames.size(); ++k) {
    const auto& r = frames[k].result;
    (r.ran_detection ? detect_ms : track_ms).push_back(r.times.total_ms);
    if (r.ran_detection && r.new_pose) ++detections_found;
    if (!r.ran_detection && r.new_pose) ++tracking_ok;
    if (!r.ran_detection && !r.new_pose) ++failures;
    if (!r.ran_detection && r.mode == rec::RecognitionMode::not_detected) ++losses;
    if (frames[k].error) {
      ++with_pose_and_truth;
      accurate += frames[k].error->translation_m * 1000.0 <= o.max_error_mm && frames[k].error->rotation_deg <= o.max_error_deg ? 1 : 0;
    }
  }
  const int redetections = std::max(0, detections_found - 1);

  if (json) {
    std::cout << "{\"model\": " << quoted(model.value()->id()) << ", \"scenes\": " << quoted(o.scenes.string())
              << ", \"frames\": " << frames.size() << ", \"detections_run\": " << detect_ms.size()
              << ", \"detections_found\": " << detections_found << ", \"redetections\": " << redetections
              << ", \"tracking_ok\": " << tracking_ok << ", \"tracking_failures\": " << failures << ", \"losses\": " << losses
              << ", \"poses_with_truth\": " << with_pose_and_truth << ", \"poses_within_tolerance\": " << accurate
              << ", \"detection_ms\": {\"mean\": " << number(mean_of(detect_ms)) << ", \"max\": " << number(max_of(detect_ms))
              << "}, \"tracking_ms\": {\"mean\": " << number(mean_of(track_ms)) << ", \"max\": " << number(max_of(track_ms))
              << "}, \"per_frame\": [";
    for (std::size_t k = 0; k < frames.size(); ++k) {
      const auto& f = frames[k];
      const auto& r = f.result;
      std::cout << (k == 0 ? "" : ", ") << "{\"file\": " << quoted(f.file) << ", \"mode\": " << quoted(rec::to_string(r.mode))
                << ", \"ran_detection\": " << (r.ran_detection ? "true" : "false")
                << ", \"new_pose\": " << (r.new_pose ? "true" : "false") << ", \"pose_seq\": " << r.pose_seq
                << ", \"consecutive_failures\": " << r.consecutive_failures << ", \"fitness_m\": " << number(r.fitness_m)
                << ", \"translation_error_mm\": " << (f.error ? number(f.error->translation_m * 1000.0) : "null")
                << ", \"rotation_error_deg\": " << (f.error ? number(f.error->rotation_deg) : "null")
                << ", \"time_ms\": " << times_json(r.times) << "}";
    }
    std::cout << "]}\n";
  } else {
    for (const auto& f : frames) {
      const auto& r = f.result;
      std::cout << f.file << "  " << std::setw(12) << rec::to_string(r.mode) << (r.ran_detection ? "  detect " : "  track  ")
                << std::setw(8) << std::fixed << std::setprecision(1) << r.times.total_ms << " ms";
      if (f.error) std::cout << "  error " << f.error->translation_m * 1000.0 << " mm " << f.error->rotation_deg << " deg";
      if (!r.new_pose) std::cout << "  (" << r.message << ")";
      std::cout << "\n";
    }
    std::cout << frames.size() << " frames: " << detect_ms.size() << " detections (" << detections_found << " found, "
              << redetections << " re-detections), " << tracking_ok << " tracking steps, " << failures << " failures, "
              << losses << " losses; tracking " << mean_of(track_ms) << " ms mean, " << max_of(track_ms)
              << " ms max; detection " << mean_of(detect_ms) << " ms mean\n";
  }
  return detections_found > 0 && accurate == with_pose_and_truth ? kFound : kNotFound;
}

}  // namespace

void add_recognition_commands(CLI::App& app) {
  auto single = std::make_shared<SingleOptions>();
  auto* one = app.add_subcommand("recognition", "find a model in one cloud; pose, error and time per stage");
  add_common(one, single->common);
  one->add_option("--scene", single->scene, "the cloud (PCD or PLY)")->required();
  one->add_option("--gt-pose", single->gt_pose, "true T_scene_model, 16 numbers row-major");
  one->add_option("--max-error-mm", single->max_error_mm, "tolerance for the exit code (with a truth)");
  one->add_option("--max-error-deg", single->max_error_deg, "tolerance for the exit code (with a truth)");
  one->callback([single] { throw CLI::RuntimeError(run_single(*single)); });

  auto sequence = std::make_shared<SequenceOptions>();
  auto* seq = app.add_subcommand("recognition-seq", "run the detect/track state machine over a folder of clouds");
  add_common(seq, sequence->common);
  seq->add_option("--scenes", sequence->scenes, "folder of clouds, processed in name order")->required();
  seq->add_option("--max-error-mm", sequence->max_error_mm, "tolerance for the exit code (with a truth)");
  seq->add_option("--max-error-deg", sequence->max_error_deg, "tolerance for the exit code (with a truth)");
  seq->callback([sequence] { throw CLI::RuntimeError(run_sequence(*sequence)); });
}

}  // namespace superion::eval
