#include "superion/runtime/engine_config.h"

#include <yaml-cpp/yaml.h>

#include "superion/servo/scenario_yaml.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <set>
#include <sstream>
#include <stdexcept>

namespace superion::runtime {
namespace {

[[noreturn]] void fail(const std::string& source, const std::string& key, const std::string& what) {
  throw std::invalid_argument(source + ": " + key + ": " + what);
}

// Every key of a map must be one of `allowed`: a typo is an error, never ignored.
void check_keys(const YAML::Node& node, const std::string& source, const std::string& path,
                const std::set<std::string>& allowed) {
  if (!node.IsMap()) fail(source, path, "must be a map");
  for (const auto& kv : node) {
    const std::string key = kv.first.as<std::string>();
    if (allowed.count(key) == 0) {
      std::string list;
      for (const auto& a : allowed) list += (list.empty() ? "" : ", ") + a;
      fail(source, path.empty() ? key : path + "." + key, "unknown key (allowed: " + list + ")");
    }
  }
}

template <class T>
T get(const YAML::Node& node, const std::string& key, const T& fallback, const std::string& source,
      const std::string& path) {
  if (!node[key]) return fallback;
  try {
    return node[key].as<T>();
  } catch (const YAML::Exception&) {
    fail(source, path + "." + key, "has the wrong type");
  }
}

double positive(double v, const std::string& source, const std::string& key, double max) {
  if (!std::isfinite(v) || v <= 0 || v > max) fail(source, key, "must be in (0, " + std::to_string(max) + "]");
  return v;
}

std::filesystem::path path_of(const YAML::Node& n, const char* key, const std::string& source, const std::string& path,
                              const std::filesystem::path& base) {
  const std::filesystem::path f = get<std::string>(n, key, "", source, path);
  return f.empty() || f.is_absolute() ? f : base / f;
}

drivers::StereoMatcherConfig parse_stereo(const YAML::Node& n, const std::string& source, const std::string& path) {
  drivers::StereoMatcherConfig c;
  if (!n) return c;
  check_keys(n, source, path, {"min_disparity", "num_disparities", "block_size", "uniqueness_ratio", "speckle_window_size",
                               "speckle_range", "max_depth_m"});
  c.min_disparity = get<int>(n, "min_disparity", c.min_disparity, source, path);
  c.num_disparities = get<int>(n, "num_disparities", c.num_disparities, source, path);
  c.block_size = get<int>(n, "block_size", c.block_size, source, path);
  c.uniqueness_ratio = get<int>(n, "uniqueness_ratio", c.uniqueness_ratio, source, path);
  c.speckle_window_size = get<int>(n, "speckle_window_size", c.speckle_window_size, source, path);
  c.speckle_range = get<int>(n, "speckle_range", c.speckle_range, source, path);
  c.max_depth_m = get<double>(n, "max_depth_m", c.max_depth_m, source, path);
  if (const std::string e = c.check(path); !e.empty()) throw std::invalid_argument(source + ": " + e);
  return c;
}

// `allowed_sources`: the AUV camera takes images (video, folder, bag), the H-ROV clouds (folder,
// stereo, bag).
InputConfig parse_input(const YAML::Node& n, const InputConfig& defaults, const std::string& source,
                        const std::string& path, const std::filesystem::path& base, const std::set<std::string>& allowed_sources) {
  InputConfig c = defaults;
  if (!n) return c;
  check_keys(n, source, path, {"source", "topic", "uri", "right_uri", "folder", "calibration", "stereo", "bag", "bag_topic",
                               "rate", "rate_hz", "loop", "publish", "retry_s"});
  c.source = get<std::string>(n, "source", c.source, source, path);
  c.topic = get<std::string>(n, "topic", c.topic, source, path);
  c.uri = get<std::string>(n, "uri", c.uri, source, path);
  c.right_uri = get<std::string>(n, "right_uri", c.right_uri, source, path);
  if (n["folder"]) c.folder = path_of(n, "folder", source, path, base);
  if (n["calibration"]) c.calibration = path_of(n, "calibration", source, path, base);
  if (n["bag"]) c.bag = path_of(n, "bag", source, path, base);
  c.stereo = parse_stereo(n["stereo"], source, path + ".stereo");
  c.bag_topic = get<std::string>(n, "bag_topic", c.bag_topic, source, path);
  c.rate = get<double>(n, "rate", c.rate, source, path);
  c.rate_hz = get<double>(n, "rate_hz", c.rate_hz, source, path);
  c.loop = get<bool>(n, "loop", c.loop, source, path);
  c.publish = get<bool>(n, "publish", c.source != "bag", source, path);
  c.retry_s = get<double>(n, "retry_s", c.retry_s, source, path);
  if (c.source != "dds" && allowed_sources.count(c.source) == 0) {
    std::string list = "dds";
    for (const auto& a : allowed_sources) list += ", " + a;
    fail(source, path + ".source", "'" + c.source + "' is not one of " + list);
  }
  if (c.topic.rfind("rt/", 0) != 0) fail(source, path + ".topic", "must be a DDS topic name starting with rt/");
  if (c.source == "video" && c.uri.empty()) fail(source, path + ".uri", "is required for source video");
  if (c.source == "folder" && c.folder.empty()) fail(source, path + ".folder", "is required for source folder");
  if (c.source == "stereo") {
    if (c.calibration.empty()) fail(source, path + ".calibration", "is required for source stereo");
    if (c.folder.empty() && (c.uri.empty() || c.right_uri.empty())) {
      fail(source, path + ".folder", "source stereo needs a folder (left/, right/) or uri and right_uri");
    }
  }
  if (c.source == "bag") {
    if (c.bag.empty()) fail(source, path + ".bag", "is required for source bag");
    std::error_code ec;
    if (!std::filesystem::is_directory(c.bag, ec)) fail(source, path + ".bag", "'" + c.bag.string() + "' is not a bag folder");
  }
  if ((c.source == "folder" || (c.source == "stereo" && !c.folder.empty()))) {
    std::error_code ec;
    if (!std::filesystem::is_directory(c.folder, ec)) fail(source, path + ".folder", "'" + c.folder.string() + "' is not a folder");
  }
  if (c.source == "stereo") {
    std::error_code ec;
    if (!std::filesystem::is_regular_file(c.calibration, ec)) fail(source, path + ".calibration", "'" + c.calibration.string() + "': no such file");
  }
  if (!(std::isfinite(c.rate) && c.rate >= 0 && c.rate <= 100)) fail(source, path + ".rate", "must be in [0, 100] (0: as fast as possible)");
  positive(c.rate_hz, source, path + ".rate_hz", 1000);
  positive(c.retry_s, source, path + ".retry_s", 60);
  return c;
}

VehicleInterfaceConfig parse_vehicle_interface(const YAML::Node& n, const std::string& source) {
  VehicleInterfaceConfig c;
  if (!n) return c;
  const std::string p = "auv.vehicle_interface";
  if (n.IsScalar()) {
    c.kind = n.as<std::string>();
  } else {
    check_keys(n, source, p, {"kind", "requester", "priority", "disable_axis"});
    c.kind = get<std::string>(n, "kind", c.kind, source, p);
    c.requester = get<std::string>(n, "requester", c.requester, source, p);
    const auto priority = get<long long>(n, "priority", c.priority, source, p);
    if (priority < 0 || priority > 1000000) fail(source, p + ".priority", "must be in [0, 1000000]");
    c.priority = static_cast<std::uint32_t>(priority);
    if (const YAML::Node axes = n["disable_axis"]) {
      if (!axes.IsSequence()) fail(source, p + ".disable_axis", "must be a list of x, y, z, roll, pitch, yaw");
      static const char* kNames[6] = {"x", "y", "z", "roll", "pitch", "yaw"};
      c.disable_axis.fill(false);
      for (const auto& a : axes) {
        const auto name = a.as<std::string>();
        const auto* it = std::find(std::begin(kNames), std::end(kNames), name);
        if (it == std::end(kNames)) fail(source, p + ".disable_axis", "'" + name + "' is not one of x, y, z, roll, pitch, yaw");
        c.disable_axis[static_cast<std::size_t>(it - std::begin(kNames))] = true;
      }
    }
  }
  if (c.kind != "twist" && c.kind != "cola2") fail(source, p, "'" + c.kind + "' is not twist or cola2");
  if (c.requester.empty() || c.requester.size() > 64) fail(source, p + ".requester", "must be 1 to 64 characters");
  return c;
}

std::string to_yaml_text(const YAML::Node& n) {
  YAML::Emitter e;
  e << n;
  return e.c_str();
}

// The `dat:` section: the DAT parameters an operator tunes.
vision::TargetTrackerConfig parse_dat(const YAML::Node& n, const std::string& source) {
  vision::TargetTrackerConfig c;
  if (!n) return c;
  const std::string p = "auv.dat";
  check_keys(n, source, p, {"tracker", "rotation", "small_turn_deg", "phog_loss_threshold", "phog_min_cell_px", "lose_at_border", "border_margin_px",
                            "phog_rescale_factor", "hold_frames", "colour_search", "colour_min_ratio", "redetect_interval_frames", "reacquire_by_tracker", "working_scale", "max_features",
                            "ratio", "ransac_threshold_px", "min_inliers"});
  c.tracker = get<std::string>(n, "tracker", c.tracker, source, p);
  // Our KCF's rotation filter (kcf, bacf; on by default): the tracked corners turn with the target.
  // Asked for with another tracker, an error; by default it just does not apply.
  const bool rotation = get<bool>(n, "rotation", c.trackers.kcf.rotation.enabled, source, p);
  c.trackers.kcf.rotation.enabled = rotation;
  c.trackers.bacf.rotation.enabled = rotation;
  if (n["rotation"] && rotation && c.tracker != "kcf" && c.tracker != "bacf") {
    throw std::invalid_argument(source + ": auv.dat.rotation: only our KCF estimates the rotation (tracker kcf or bacf, not " +
                                c.tracker + ")");
  }
  // Small turns taken only in part (15 degrees by default; 0, every turn, for a servo holding its
  // heading from a down-looking camera: config/sim.yaml).
  if (n["small_turn_deg"] && !rotation) {
    throw std::invalid_argument(source + ": auv.dat.small_turn_deg: needs auv.dat.rotation: true");
  }
  const double small_turn = get<double>(n, "small_turn_deg", c.trackers.kcf.rotation.small_turn_deg, source, p);
  c.trackers.kcf.rotation.small_turn_deg = small_turn;
  c.trackers.bacf.rotation.small_turn_deg = small_turn;
  c.phog_loss_threshold = get<double>(n, "phog_loss_threshold", c.phog_loss_threshold, source, p);
  c.phog_min_cell_px = get<double>(n, "phog_min_cell_px", c.phog_min_cell_px, source, p);
  c.lose_at_border = get<bool>(n, "lose_at_border", c.lose_at_border, source, p);
  c.border_margin_px = get<double>(n, "border_margin_px", c.border_margin_px, source, p);
  c.phog_rescale_factor = get<double>(n, "phog_rescale_factor", c.phog_rescale_factor, source, p);
  c.hold_frames = get<int>(n, "hold_frames", c.hold_frames, source, p);
  c.colour_search = get<bool>(n, "colour_search", c.colour_search, source, p);
  c.colour_min_ratio = get<double>(n, "colour_min_ratio", c.colour_min_ratio, source, p);
  c.redetect_interval_frames = get<int>(n, "redetect_interval_frames", c.redetect_interval_frames, source, p);
  c.reacquire_by_tracker = get<bool>(n, "reacquire_by_tracker", c.reacquire_by_tracker, source, p);
  c.detector.working_scale = get<double>(n, "working_scale", c.detector.working_scale, source, p);
  c.detector.sift.max_features = get<int>(n, "max_features", c.detector.sift.max_features, source, p);
  c.detector.index.ratio = get<double>(n, "ratio", c.detector.index.ratio, source, p);
  c.detector.homography.ransac_threshold_px =
      get<double>(n, "ransac_threshold_px", c.detector.homography.ransac_threshold_px, source, p);
  c.detector.min_inliers = get<int>(n, "min_inliers", c.detector.min_inliers, source, p);
  try {
    c.validate("auv.dat");
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(source + ": " + e.what());
  }
  return c;
}

AuvConfig parse_auv(const YAML::Node& n, const std::string& source, const std::filesystem::path& base) {
  AuvConfig c;
  if (!n) return c;
  check_keys(n, source, "auv", {"camera", "altitude_topic", "navigation_topic", "velocity_topic", "vehicle_interface", "control_rate_hz",
                                "max_frame_age_s", "max_altitude_age_s", "frame_buffer_s", "preview", "dat", "ibvs"});
  c.camera = parse_input(n["camera"], c.camera, source, "auv.camera", base, {"video", "folder", "bag"});
  c.vehicle_interface = parse_vehicle_interface(n["vehicle_interface"], source);
  if (c.vehicle_interface.kind == "cola2") c.velocity_topic = "rt/superion/auv/controller/body_velocity_req";
  c.altitude_topic = get<std::string>(n, "altitude_topic", c.altitude_topic, source, "auv");
  c.navigation_topic = get<std::string>(n, "navigation_topic", c.navigation_topic, source, "auv");
  c.velocity_topic = get<std::string>(n, "velocity_topic", c.velocity_topic, source, "auv");
  c.control_rate_hz = positive(get<double>(n, "control_rate_hz", c.control_rate_hz, source, "auv"), source, "auv.control_rate_hz", 200);
  c.max_frame_age_s = positive(get<double>(n, "max_frame_age_s", c.max_frame_age_s, source, "auv"), source, "auv.max_frame_age_s", 10);
  c.max_altitude_age_s = positive(get<double>(n, "max_altitude_age_s", c.max_altitude_age_s, source, "auv"), source, "auv.max_altitude_age_s", 60);
  c.frame_buffer_s = positive(get<double>(n, "frame_buffer_s", c.frame_buffer_s, source, "auv"), source, "auv.frame_buffer_s", 60);
  if (const YAML::Node pv = n["preview"]) {
    check_keys(pv, source, "auv.preview", {"rate_hz", "width_px", "jpeg_quality"});
    c.preview_rate_hz = get<double>(pv, "rate_hz", c.preview_rate_hz, source, "auv.preview");
    c.preview_width_px = get<int>(pv, "width_px", c.preview_width_px, source, "auv.preview");
    c.preview_jpeg_quality = get<int>(pv, "jpeg_quality", c.preview_jpeg_quality, source, "auv.preview");
    if (!(c.preview_rate_hz >= 0 && c.preview_rate_hz <= 60)) fail(source, "auv.preview.rate_hz", "must be in [0, 60]");
    if (c.preview_width_px < 32 || c.preview_width_px > 4096) fail(source, "auv.preview.width_px", "must be in [32, 4096]");
    if (c.preview_jpeg_quality < 1 || c.preview_jpeg_quality > 100) fail(source, "auv.preview.jpeg_quality", "must be in [1, 100]");
  }
  c.dat = parse_dat(n["dat"], source);
  if (n["ibvs"]) {
    try {
      c.ibvs = servo::parse_ibvs_config(to_yaml_text(n["ibvs"]));
    } catch (const std::invalid_argument& e) {
      throw std::invalid_argument(source + ": auv.ibvs: " + e.what());
    }
  }
  return c;
}

HrovConfig parse_hrov(const YAML::Node& n, const std::string& source, const std::filesystem::path& base) {
  HrovConfig c;
  c.models_dir = base / c.models_dir;
  if (!n) return c;
  check_keys(n, source, "hrov", {"cloud", "navigation_topic", "models_dir", "model", "world_frame", "recognition"});
  c.cloud = parse_input(n["cloud"], c.cloud, source, "hrov.cloud", base, {"folder", "stereo", "bag"});
  c.navigation_topic = get<std::string>(n, "navigation_topic", c.navigation_topic, source, "hrov");
  if (n["models_dir"]) {
    const std::filesystem::path d = get<std::string>(n, "models_dir", "", source, "hrov");
    c.models_dir = d.is_absolute() ? d : base / d;
  }
  c.model = get<std::string>(n, "model", c.model, source, "hrov");
  c.world_frame = get<std::string>(n, "world_frame", c.world_frame, source, "hrov");
  if (n["recognition"]) {
    try {
      c.recognition = recognition::parse_recognizer_config(to_yaml_text(n["recognition"]), source + ": hrov.recognition");
    } catch (const std::invalid_argument& e) {
      throw std::invalid_argument(e.what());
    }
  }
  return c;
}

}  // namespace

void EngineConfig::validate() const {
  if (!auv && !hrov) throw std::invalid_argument("engine.roles: at least one of auv, hrov");
  if (!(heartbeat_rate_hz > 0 && heartbeat_rate_hz <= 50)) throw std::invalid_argument("engine.heartbeat_rate_hz: must be in (0, 50]");
  if (!(operator_timeout_s == 0 || (operator_timeout_s >= 0.2 && operator_timeout_s <= 600)))
    throw std::invalid_argument("engine.operator_timeout_s: must be 0 (off) or in [0.2, 600]");
  if (!(max_commands_per_s >= 1 && max_commands_per_s <= 100000))
    throw std::invalid_argument("engine.max_commands_per_s: must be in [1, 100000]");
  if (auv) {
    auv_config.dat.validate("auv.dat");
    auv_config.ibvs.validate();
  }
  if (hrov) hrov_config.recognition.validate();
}

EngineConfig parse_engine_config(const std::string& yaml_text, const std::string& source,
                                 const std::filesystem::path& base_dir) {
  YAML::Node root;
  try {
    root = YAML::Load(yaml_text);
  } catch (const YAML::Exception& e) {
    throw std::invalid_argument(source + ": not valid YAML: " + e.what());
  }
  if (!root || root.IsNull()) root = YAML::Node(YAML::NodeType::Map);
  check_keys(root, source, "", {"engine", "auv", "hrov"});
  EngineConfig c;
  if (const YAML::Node e = root["engine"]) {
    check_keys(e, source, "engine",
               {"name", "roles", "heartbeat_rate_hz", "realtime_priority", "lock_memory", "cpu_affinity", "operator_timeout_s",
                "max_commands_per_s"});
    c.operator_timeout_s = get<double>(e, "operator_timeout_s", c.operator_timeout_s, source, "engine");
    c.max_commands_per_s = get<double>(e, "max_commands_per_s", c.max_commands_per_s, source, "engine");
    c.realtime_priority = get<int>(e, "realtime_priority", c.realtime_priority, source, "engine");
    if (c.realtime_priority < 0 || c.realtime_priority > 99) fail(source, "engine.realtime_priority", "must be in [0, 99] (0: off)");
    c.lock_memory = get<bool>(e, "lock_memory", c.lock_memory, source, "engine");
    if (const YAML::Node cpus = e["cpu_affinity"]) {
      if (!cpus.IsSequence() || cpus.size() == 0) fail(source, "engine.cpu_affinity", "must be a non-empty list of CPU ids");
      for (const auto& cpu : cpus) {
        int id = -1;
        try {
          id = cpu.as<int>();
        } catch (const YAML::Exception&) {
          fail(source, "engine.cpu_affinity", "'" + cpu.as<std::string>("?") + "' is not a CPU id");
        }
        if (id < 0 || id > 1023) fail(source, "engine.cpu_affinity", std::to_string(id) + " is not in [0, 1023]");
        c.cpu_affinity.push_back(id);
      }
    }
    c.name = get<std::string>(e, "name", c.name, source, "engine");
    c.heartbeat_rate_hz = get<double>(e, "heartbeat_rate_hz", c.heartbeat_rate_hz, source, "engine");
    if (e["roles"]) {
      if (!e["roles"].IsSequence()) fail(source, "engine.roles", "must be a list of auv, hrov");
      for (const auto& r : e["roles"]) {
        const auto role = r.as<std::string>();
        if (role == "auv") {
          c.auv = true;
        } else if (role == "hrov") {
          c.hrov = true;
        } else {
          fail(source, "engine.roles", "'" + role + "' is not auv or hrov");
        }
      }
    }
  }
  c.auv_config = parse_auv(root["auv"], source, base_dir);
  c.hrov_config = parse_hrov(root["hrov"], source, base_dir);
  if (!c.auv && !c.hrov) {  // roles default to the sections present
    c.auv = static_cast<bool>(root["auv"]);
    c.hrov = static_cast<bool>(root["hrov"]);
  }
  try {
    c.validate();
  } catch (const std::invalid_argument& e) {
    const std::string what = e.what();
    if (what.rfind(source, 0) == 0) throw;
    throw std::invalid_argument(source + ": " + what);
  }
  return c;
}

EngineConfig load_engine_config(const std::filesystem::path& file) {
  std::ifstream in(file);
  if (!in) throw std::invalid_argument(file.string() + ": cannot read the configuration");
  std::stringstream text;
  text << in.rdbuf();
  return parse_engine_config(text.str(), file.string(), file.parent_path());
}

}  // namespace superion::runtime
