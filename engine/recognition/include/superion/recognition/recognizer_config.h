#pragma once
// Every parameter of the recognition pipeline, with its default and unit, and the strict YAML
// loader. Sections and keys in the YAML are the member names here (docs/recognition.md lists them).

#include <cstddef>
#include <filesystem>
#include <string>

#include "superion/recognition/height_slices.h"
#include "superion/recognition/icp.h"
#include "superion/recognition/preprocess.h"
#include "superion/recognition/seabed.h"
#include "superion/recognition/visibility.h"

namespace superion::recognition {

// When a registration counts as the target found. The reference implementation accepted PCL
// fitness (a mean squared distance) below 8.6e-5 m^2, i.e. about 9 mm RMS.
struct AcceptanceConfig {
  double max_fitness_m = 0.009;
  double min_inlier_ratio = 0.7;

  [[nodiscard]] bool accepts(const RegistrationResult& r) const {
    return r.fitness_m <= max_fitness_m && r.inlier_ratio >= min_inlier_ratio;
  }
  void validate() const;
};

struct DetectionConfig {
  double object_min_height_m = 0.02;      // above the seabed plane: standing on it
  double cluster_tolerance_m = 0.015;     // grid cell of the clustering inside a slice
  std::size_t min_cluster_points = 15;
  double max_cluster_extent_factor = 1.3;  // x model diameter: a wider cluster is not the target
  double candidate_merge_factor = 0.3;     // x model diameter: closer candidates (horizontally) merge
  double candidate_cell_factor = 0.0;      // x model diameter: > 0 also cuts clusters into cells (piles)
  std::size_t max_candidates = 8;
  int yaw_seeds = 12;                      // orientations about the vertical (per symmetry period)
  std::size_t coarse_model_points = 200;
  int coarse_first_round_iterations = 4;   // from every seed; then the best go on
  std::size_t coarse_survivors = 12;       // seeds that go on to the full coarse schedule
  std::size_t fine_model_points = 1500;
  std::size_t refined_hypotheses = 3;      // best coarse results refined on the full cloud
  double refine_stop_inlier_ratio = 0.9;   // an accepted refinement this good ends the refining
  bool retry_without_plane_removal = true;
  IcpConfig coarse_icp = default_coarse_icp();
  IcpConfig fine_icp = default_fine_icp();

  static IcpConfig default_coarse_icp();
  static IcpConfig default_fine_icp();
  void validate() const;
};

struct TrackingConfig {
  double crop_margin_m = 0.15;        // crop radius = model radius + this, around the predicted centre
  double voxel_size_m = 0.01;
  std::size_t model_points = 800;
  std::size_t min_scene_points = 30;
  double revisit_translation_m = 0.01;   // a step that moved more registers again with the new
  double revisit_rotation_deg = 2.0;     // visible part of the model
  IcpConfig icp = default_tracking_icp();

  static IcpConfig default_tracking_icp();
  void validate() const;
};

struct RecognizerConfig {
  Eigen::Isometry3d T_robot_sensor = Eigen::Isometry3d::Identity();  // the sensor's mount
  PreprocessConfig preprocess;
  SeabedConfig seabed;
  SliceConfig slices;
  DetectionConfig detection;
  TrackingConfig tracking;
  VisibilityConfig visibility;
  AcceptanceConfig acceptance;
  int max_consecutive_failures = 5;  // tracking failures before going back to detection

  void validate() const;  // throws std::invalid_argument naming the key and its allowed range
};

// Strict: an unknown key or a bad value throws std::invalid_argument naming it; missing keys keep
// their defaults; the result is validated.
[[nodiscard]] RecognizerConfig parse_recognizer_config(const std::string& yaml_text, const std::string& source);
[[nodiscard]] RecognizerConfig load_recognizer_config(const std::filesystem::path& path);
// Every key with its current value, in the loader's format.
[[nodiscard]] std::string recognizer_config_yaml(const RecognizerConfig& config);

}  // namespace superion::recognition
