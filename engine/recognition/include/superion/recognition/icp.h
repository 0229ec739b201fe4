#pragma once
// Iterative closest point registration of a source (the model) to a target (the scene).
//
// - The target is a RegistrationTarget: its points and kd-tree, built once per cloud and shared
//   by every registration on that cloud.
// - Correspondences: nearest target point within a gate that shrinks geometrically (by
//   correspondence_distance_decay) from initial_correspondence_distance_m to
//   final_correspondence_distance_m - wide to capture, tight to be precise - each time the pose
//   has settled under the current gate (the last step moved the points by less than
//   schedule_settle_fraction of it; 1e6 shrinks it every iteration). Then the worst trim_fraction
//   of them are dropped (trimmed ICP, Chetverikov et al. 2002).
// - point_to_point: closed-form rigid fit of the correspondences (Arun, Huang & Blostein 1987).
//   point_to_plane: one Gauss-Newton step on the distances to the source's tangent planes
//   (Chen & Medioni 1992; linearisation as in Low 2004), with the normals of the model, so the
//   scene needs none; plus point_weight times the point-to-point distance, which keeps the pull
//   along a face that the plane distance alone does not feel (a box sliding along its length).
// - Converged when, at the final gate, a step moves the matched points (RMS) by less than
//   translation_tolerance_m and turns them by less than rotation_tolerance_deg.
// - Fitness is the RMS nearest-neighbour distance in metres of the source points within
//   final_correspondence_distance_m; inlier_ratio is the fraction of source points within
//   inlier_distance_m. (PCL's getFitnessScore is a mean *squared* distance: not this.)

#include <cstddef>
#include <limits>
#include <string>

#include "superion/recognition/kdtree.h"

namespace superion::recognition {

enum class IcpMetric { point_to_point, point_to_plane };

struct IcpConfig {
  IcpMetric metric = IcpMetric::point_to_plane;
  int max_iterations = 30;
  double initial_correspondence_distance_m = 0.05;
  double final_correspondence_distance_m = 0.015;
  double correspondence_distance_decay = 0.7;  // per tightening, in (0, 1]
  double schedule_settle_fraction = 0.1;       // of the gate: a smaller step tightens it
  double trim_fraction = 0.1;                  // of the correspondences, the worst dropped
  double point_weight = 0.0;                   // point_to_plane: weight of the point-to-point term
  double translation_tolerance_m = 1e-4;
  double rotation_tolerance_deg = 0.01;
  double inlier_distance_m = 0.01;

  // Throws std::invalid_argument naming "<section>.<name>".
  void validate(const std::string& section = "icp") const;
};

struct RegistrationResult {
  Eigen::Isometry3d T_target_source = Eigen::Isometry3d::Identity();
  bool converged = false;
  int iterations = 0;
  std::size_t num_source_points = 0;
  std::size_t num_correspondences = 0;  // in the last iteration, after trimming
  std::size_t num_inliers = 0;
  double fitness_m = std::numeric_limits<double>::infinity();
  double inlier_ratio = 0.0;
};

// The scene side of a registration: points and their kd-tree.
class RegistrationTarget {
 public:
  RegistrationTarget() = default;
  explicit RegistrationTarget(Points3f points) : points_(std::move(points)), tree_(points_) {}

  [[nodiscard]] const Points3f& points() const { return points_; }
  [[nodiscard]] const KdTree3f& tree() const { return tree_; }
  [[nodiscard]] bool empty() const { return points_.empty(); }
  [[nodiscard]] std::size_t size() const { return points_.size(); }

 private:
  Points3f points_;
  KdTree3f tree_;
};

// source_normals: one per source point, needed by point_to_plane (point_to_point is used when
// they are missing). Returns T_target_source.
[[nodiscard]] RegistrationResult align_icp(const Points3f& source, const Normals3f& source_normals,
                                           const RegistrationTarget& target,
                                           const Eigen::Isometry3d& T_target_source_initial, const IcpConfig& config);

struct FitQuality {
  double fitness_m = std::numeric_limits<double>::infinity();  // RMS NN distance within max_distance_m
  double inlier_ratio = 0.0;                                   // fraction within inlier_distance_m
  std::size_t num_inliers = 0;
};

[[nodiscard]] FitQuality evaluate_fit(const Points3f& source, const RegistrationTarget& target,
                                      const Eigen::Isometry3d& T_target_source, double max_distance_m,
                                      double inlier_distance_m);

}  // namespace superion::recognition
