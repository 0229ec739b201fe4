#include "superion/recognition/recognizer_config.h"

#include <fstream>
#include <iomanip>
#include <sstream>
#include <stdexcept>

#include "config_check.h"
#include "superion/recognition/model_library.h"
#include "yaml_fields.h"

namespace superion::recognition {

IcpConfig DetectionConfig::default_coarse_icp() {
  IcpConfig c;
  c.max_iterations = 10;
  c.initial_correspondence_distance_m = 0.08;
  c.final_correspondence_distance_m = 0.02;
  c.correspondence_distance_decay = 0.75;
  c.trim_fraction = 0.0;
  c.point_weight = 0.3;
  c.translation_tolerance_m = 5e-4;
  c.rotation_tolerance_deg = 0.05;
  c.inlier_distance_m = 0.015;
  return c;
}

IcpConfig DetectionConfig::default_fine_icp() {
  IcpConfig c;
  c.max_iterations = 30;
  c.initial_correspondence_distance_m = 0.03;
  c.final_correspondence_distance_m = 0.015;
  c.correspondence_distance_decay = 0.7;
  c.trim_fraction = 0.0;
  c.point_weight = 0.1;
  c.inlier_distance_m = 0.01;
  return c;
}

IcpConfig TrackingConfig::default_tracking_icp() {
  IcpConfig c;
  c.max_iterations = 20;
  c.initial_correspondence_distance_m = 0.04;
  c.final_correspondence_distance_m = 0.015;
  c.correspondence_distance_decay = 0.7;
  c.trim_fraction = 0.0;
  c.point_weight = 0.0;  // from a nearby prediction nothing slides: pure point-to-plane, the most precise
  c.inlier_distance_m = 0.01;
  return c;
}

void AcceptanceConfig::validate() const {
  detail::require_positive_up_to("acceptance.max_fitness_m", max_fitness_m, 1.0);
  detail::require_in_range("acceptance.min_inlier_ratio", min_inlier_ratio, 0.0, 1.0);
}

void DetectionConfig::validate() const {
  detail::require_in_range("detection.object_min_height_m", object_min_height_m, 0.0, 10.0);
  detail::require_positive_up_to("detection.cluster_tolerance_m", cluster_tolerance_m, 1.0);
  detail::require_in_range("detection.min_cluster_points", static_cast<double>(min_cluster_points), 1.0, 1e7);
  detail::require_positive_up_to("detection.max_cluster_extent_factor", max_cluster_extent_factor, 100.0);
  detail::require_in_range("detection.candidate_merge_factor", candidate_merge_factor, 0.0, 10.0);
  detail::require_in_range("detection.candidate_cell_factor", candidate_cell_factor, 0.0, 10.0);
  detail::require_in_range("detection.max_candidates", static_cast<double>(max_candidates), 1.0, 1000.0);
  detail::require_in_range("detection.yaw_seeds", yaw_seeds, 1, 360);
  detail::require_in_range("detection.coarse_model_points", static_cast<double>(coarse_model_points), 10.0, 1e6);
  detail::require_in_range("detection.coarse_first_round_iterations", coarse_first_round_iterations, 1, 10000);
  detail::require_in_range("detection.coarse_survivors", static_cast<double>(coarse_survivors), 1.0, 100000.0);
  detail::require_in_range("detection.fine_model_points", static_cast<double>(fine_model_points), 10.0, 1e7);
  detail::require_in_range("detection.refined_hypotheses", static_cast<double>(refined_hypotheses), 1.0, 100.0);
  detail::require_in_range("detection.refine_stop_inlier_ratio", refine_stop_inlier_ratio, 0.0, 1.0);
  coarse_icp.validate("detection.coarse_icp");
  fine_icp.validate("detection.fine_icp");
}

void TrackingConfig::validate() const {
  detail::require_in_range("tracking.crop_margin_m", crop_margin_m, 0.0, 10.0);
  detail::require_positive_up_to("tracking.voxel_size_m", voxel_size_m, 1.0);
  detail::require_in_range("tracking.model_points", static_cast<double>(model_points), 10.0, 1e7);
  detail::require_in_range("tracking.min_scene_points", static_cast<double>(min_scene_points), 1.0, 1e7);
  detail::require_in_range("tracking.revisit_translation_m", revisit_translation_m, 0.0, 10.0);
  detail::require_in_range("tracking.revisit_rotation_deg", revisit_rotation_deg, 0.0, 180.0);
  icp.validate("tracking.icp");
}

void RecognizerConfig::validate() const {
  const Eigen::Matrix3d R = T_robot_sensor.linear();
  detail::require(T_robot_sensor.matrix().allFinite() && (R.transpose() * R - Eigen::Matrix3d::Identity()).norm() < 1e-3,
                  "T_robot_sensor: the rotation part is not a rotation matrix");
  preprocess.validate();
  seabed.validate();
  slices.validate();
  detection.validate();
  tracking.validate();
  visibility.validate();
  acceptance.validate();
  detail::require_in_range("max_consecutive_failures", max_consecutive_failures, 1, 1000000);
}

namespace {

using detail::YamlHandlers;

template <class T>
auto number_into(T& out) {
  return [&out](const YAML::Node& n, const std::string& key) {
    if constexpr (std::is_integral_v<T>) {
      const long long v = detail::yaml_integer(n, key);
      if (v < 0 && std::is_unsigned_v<T>) throw detail::YamlError(key + " = " + std::to_string(v) + " must not be negative");
      out = static_cast<T>(v);
    } else {
      out = static_cast<T>(detail::yaml_number(n, key));
    }
  };
}

auto bool_into(bool& out) {
  return [&out](const YAML::Node& n, const std::string& key) { out = detail::yaml_bool(n, key); };
}

auto icp_into(IcpConfig& c) {
  return [&c](const YAML::Node& node, const std::string& prefix) {
    detail::read_yaml_map(
        node, prefix,
        {{"metric",
          [&c](const YAML::Node& n, const std::string& key) {
            const std::string s = detail::yaml_string(n, key);
            if (s == "point_to_plane") c.metric = IcpMetric::point_to_plane;
            else if (s == "point_to_point") c.metric = IcpMetric::point_to_point;
            else throw detail::YamlError(key + ": '" + s + "' is not one of point_to_plane, point_to_point");
          }},
         {"max_iterations", number_into(c.max_iterations)},
         {"initial_correspondence_distance_m", number_into(c.initial_correspondence_distance_m)},
         {"final_correspondence_distance_m", number_into(c.final_correspondence_distance_m)},
         {"correspondence_distance_decay", number_into(c.correspondence_distance_decay)},
         {"schedule_settle_fraction", number_into(c.schedule_settle_fraction)},
         {"trim_fraction", number_into(c.trim_fraction)},
         {"point_weight", number_into(c.point_weight)},
         {"translation_tolerance_m", number_into(c.translation_tolerance_m)},
         {"rotation_tolerance_deg", number_into(c.rotation_tolerance_deg)},
         {"inlier_distance_m", number_into(c.inlier_distance_m)}});
  };
}

template <class F>
auto section(F&& handlers_of) {
  return [handlers_of](const YAML::Node& node, const std::string& prefix) {
    detail::read_yaml_map(node, prefix, handlers_of());
  };
}

void emit_icp(std::ostream& os, const std::string& indent, const IcpConfig& c) {
  os << indent << "metric: " << (c.metric == IcpMetric::point_to_plane ? "point_to_plane" : "point_to_point") << "\n"
     << indent << "max_iterations: " << c.max_iterations << "\n"
     << indent << "initial_correspondence_distance_m: " << c.initial_correspondence_distance_m << "\n"
     << indent << "final_correspondence_distance_m: " << c.final_correspondence_distance_m << "\n"
     << indent << "correspondence_distance_decay: " << c.correspondence_distance_decay << "\n"
     << indent << "schedule_settle_fraction: " << c.schedule_settle_fraction << "\n"
     << indent << "trim_fraction: " << c.trim_fraction << "\n"
     << indent << "point_weight: " << c.point_weight << "\n"
     << indent << "translation_tolerance_m: " << c.translation_tolerance_m << "\n"
     << indent << "rotation_tolerance_deg: " << c.rotation_tolerance_deg << "\n"
     << indent << "inlier_distance_m: " << c.inlier_distance_m << "\n";
}

}  // namespace

RecognizerConfig parse_recognizer_config(const std::string& yaml_text, const std::string& source) {
  RecognizerConfig c;
  try {
    const YAML::Node root = YAML::Load(yaml_text);
    if (root.IsNull()) {
      c.validate();
      return c;
    }
    auto& p = c.preprocess;
    auto& s = c.seabed;
    auto& sl = c.slices;
    auto& d = c.detection;
    auto& t = c.tracking;
    auto& v = c.visibility;
    auto& a = c.acceptance;
    detail::read_yaml_map(
        root, "",
        {{"T_robot_sensor",
          [&c](const YAML::Node& n, const std::string& key) {
            const auto T = isometry_from_row_major(detail::yaml_numbers(n, key, 16));
            if (!T) throw detail::YamlError(key + ": " + T.error());
            c.T_robot_sensor = T.value();
          }},
         {"max_consecutive_failures", number_into(c.max_consecutive_failures)},
         {"preprocess", section([&p] {
            return YamlHandlers{{"min_range_m", number_into(p.min_range_m)},
                                {"max_range_m", number_into(p.max_range_m)},
                                {"voxel_size_m", number_into(p.voxel_size_m)},
                                {"outlier_neighbours", number_into(p.outlier_neighbours)},
                                {"outlier_stddev_multiplier", number_into(p.outlier_stddev_multiplier)},
                                {"max_voxels", number_into(p.max_voxels)},
                                {"min_points", number_into(p.min_points)}};
          })},
         {"seabed", section([&s] {
            return YamlHandlers{{"distance_threshold_m", number_into(s.distance_threshold_m)},
                                {"max_tilt_deg", number_into(s.max_tilt_deg)},
                                {"ransac_iterations", number_into(s.ransac_iterations)},
                                {"ransac_sample_points", number_into(s.ransac_sample_points)},
                                {"min_inlier_fraction", number_into(s.min_inlier_fraction)},
                                {"seed", number_into(s.seed)}};
          })},
         {"slices", section([&sl] {
            return YamlHandlers{{"slice_height_m", number_into(sl.slice_height_m)},
                                {"slice_step_m", number_into(sl.slice_step_m)},
                                {"min_points_per_slice", number_into(sl.min_points_per_slice)},
                                {"max_slices", number_into(sl.max_slices)}};
          })},
         {"detection", section([&d] {
            return YamlHandlers{{"object_min_height_m", number_into(d.object_min_height_m)},
                                {"cluster_tolerance_m", number_into(d.cluster_tolerance_m)},
                                {"min_cluster_points", number_into(d.min_cluster_points)},
                                {"max_cluster_extent_factor", number_into(d.max_cluster_extent_factor)},
                                {"candidate_merge_factor", number_into(d.candidate_merge_factor)},
                                {"candidate_cell_factor", number_into(d.candidate_cell_factor)},
                                {"max_candidates", number_into(d.max_candidates)},
                                {"yaw_seeds", number_into(d.yaw_seeds)},
                                {"coarse_model_points", number_into(d.coarse_model_points)},
                                {"coarse_first_round_iterations", number_into(d.coarse_first_round_iterations)},
                                {"coarse_survivors", number_into(d.coarse_survivors)},
                                {"fine_model_points", number_into(d.fine_model_points)},
                                {"refined_hypotheses", number_into(d.refined_hypotheses)},
                                {"refine_stop_inlier_ratio", number_into(d.refine_stop_inlier_ratio)},
                                {"retry_without_plane_removal", bool_into(d.retry_without_plane_removal)},
                                {"coarse_icp", icp_into(d.coarse_icp)},
                                {"fine_icp", icp_into(d.fine_icp)}};
          })},
         {"tracking", section([&t] {
            return YamlHandlers{{"crop_margin_m", number_into(t.crop_margin_m)},
                                {"voxel_size_m", number_into(t.voxel_size_m)},
                                {"model_points", number_into(t.model_points)},
                                {"min_scene_points", number_into(t.min_scene_points)},
                                {"revisit_translation_m", number_into(t.revisit_translation_m)},
                                {"revisit_rotation_deg", number_into(t.revisit_rotation_deg)},
                                {"icp", icp_into(t.icp)}};
          })},
         {"visibility", section([&v] {
            return YamlHandlers{{"max_view_angle_deg", number_into(v.max_view_angle_deg)},
                                {"depth_tolerance_m", number_into(v.depth_tolerance_m)},
                                {"bin_size_factor", number_into(v.bin_size_factor)}};
          })},
         {"acceptance", section([&a] {
            return YamlHandlers{{"max_fitness_m", number_into(a.max_fitness_m)},
                                {"min_inlier_ratio", number_into(a.min_inlier_ratio)}};
          })}});
  } catch (const YAML::Exception& e) {
    throw std::invalid_argument(source + ": YAML does not parse: " + e.what());
  } catch (const detail::YamlError& e) {
    throw std::invalid_argument(source + ": " + e.what());
  }
  try {
    c.validate();
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(source + ": " + e.what());
  }
  return c;
}

RecognizerConfig load_recognizer_config(const std::filesystem::path& path) {
  std::ifstream in(path);
  if (!in) throw std::invalid_argument("cannot open recognition configuration " + path.string());
  std::ostringstream text;
  text << in.rdbuf();
  return parse_recognizer_config(text.str(), path.string());
}

std::string recognizer_config_yaml(const RecognizerConfig& c) {
  std::ostringstream os;
  os << std::setprecision(9);
  const auto T = row_major(c.T_robot_sensor);
  os << "T_robot_sensor: [";
  for (std::size_t i = 0; i < T.size(); ++i) os << (i == 0 ? "" : ", ") << T[i];
  os << "]\n";
  os << "max_consecutive_failures: " << c.max_consecutive_failures << "\n";
  const auto& p = c.preprocess;
  os << "preprocess:\n  min_range_m: " << p.min_range_m << "\n  max_range_m: " << p.max_range_m
     << "\n  voxel_size_m: " << p.voxel_size_m << "\n  outlier_neighbours: " << p.outlier_neighbours
     << "\n  outlier_stddev_multiplier: " << p.outlier_stddev_multiplier << "\n  max_voxels: " << p.max_voxels
     << "\n  min_points: " << p.min_points << "\n";
  const auto& s = c.seabed;
  os << "seabed:\n  distance_threshold_m: " << s.distance_threshold_m << "\n  max_tilt_deg: " << s.max_tilt_deg
     << "\n  ransac_iterations: " << s.ransac_iterations << "\n  ransac_sample_points: " << s.ransac_sample_points
     << "\n  min_inlier_fraction: " << s.min_inlier_fraction << "\n  seed: " << s.seed << "\n";
  const auto& sl = c.slices;
  os << "slices:\n  slice_height_m: " << sl.slice_height_m << "\n  slice_step_m: " << sl.slice_step_m
     << "\n  min_points_per_slice: " << sl.min_points_per_slice << "\n  max_slices: " << sl.max_slices << "\n";
  const auto& d = c.detection;
  os << "detection:\n  object_min_height_m: " << d.object_min_height_m << "\n  cluster_tolerance_m: "
     << d.cluster_tolerance_m << "\n  min_cluster_points: " << d.min_cluster_points
     << "\n  max_cluster_extent_factor: " << d.max_cluster_extent_factor
     << "\n  candidate_merge_factor: " << d.candidate_merge_factor
     << "\n  candidate_cell_factor: " << d.candidate_cell_factor << "\n  max_candidates: " << d.max_candidates
     << "\n  yaw_seeds: " << d.yaw_seeds << "\n  coarse_model_points: " << d.coarse_model_points
     << "\n  coarse_first_round_iterations: " << d.coarse_first_round_iterations
     << "\n  coarse_survivors: " << d.coarse_survivors
     << "\n  fine_model_points: " << d.fine_model_points << "\n  refined_hypotheses: " << d.refined_hypotheses
     << "\n  refine_stop_inlier_ratio: " << d.refine_stop_inlier_ratio
     << "\n  retry_without_plane_removal: " << (d.retry_without_plane_removal ? "true" : "false") << "\n";
  os << "  coarse_icp:\n";
  emit_icp(os, "    ", d.coarse_icp);
  os << "  fine_icp:\n";
  emit_icp(os, "    ", d.fine_icp);
  const auto& t = c.tracking;
  os << "tracking:\n  crop_margin_m: " << t.crop_margin_m << "\n  voxel_size_m: " << t.voxel_size_m
     << "\n  model_points: " << t.model_points << "\n  min_scene_points: " << t.min_scene_points
     << "\n  revisit_translation_m: " << t.revisit_translation_m << "\n  revisit_rotation_deg: " << t.revisit_rotation_deg
     << "\n  icp:\n";
  emit_icp(os, "    ", t.icp);
  const auto& v = c.visibility;
  os << "visibility:\n  max_view_angle_deg: " << v.max_view_angle_deg << "\n  depth_tolerance_m: "
     << v.depth_tolerance_m << "\n  bin_size_factor: " << v.bin_size_factor << "\n";
  os << "acceptance:\n  max_fitness_m: " << c.acceptance.max_fitness_m
     << "\n  min_inlier_ratio: " << c.acceptance.min_inlier_ratio << "\n";
  return os.str();
}

}  // namespace superion::recognition
