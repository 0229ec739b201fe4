#pragma once
// Which model points a sensor can see, for a model at a given pose: the part of a whole object
// that faces the sensor is all a cloud can hold, so registering the hidden side would only add
// wrong correspondences. Two tests (Katz et al. 2007 discuss the problem in general):
// - back faces: a point whose outward normal turns away from the sensor (beyond
//   max_view_angle_deg from the line of sight) is hidden or seen too obliquely to be measured;
// - self-occlusion: a z-buffer over direction bins around the line of sight keeps, in each bin,
//   the points within depth_tolerance_m of the nearest one.
// A model that is a partial view (ModelSurface::view) is wholly visible. When only a few visible
// points are wanted, only a prefix of the (randomly ordered) model is tested, with bins and depth
// tolerance widened to its sparser sampling: the coarse registrations need 200 points, not 15,000.

#include <cstddef>
#include <vector>

#include "superion/recognition/model.h"

namespace superion::recognition {

struct VisibilityConfig {
  double max_view_angle_deg = 80.0;
  double depth_tolerance_m = 0.02;
  double bin_size_factor = 2.5;  // direction bin = factor * model spacing, seen from the model's range

  void validate() const;  // throws std::invalid_argument naming "visibility.<name>"
};

// Indices of visible model points for a sensor at the origin of the frame in which the model has
// pose T_frame_model, in model order (so the first max_points are a uniform subsample).
[[nodiscard]] std::vector<int> visible_points(const TargetModel& model, const Eigen::Isometry3d& T_frame_model,
                                              const VisibilityConfig& config, std::size_t max_points);

// The model points and normals at those indices (model frame), ready for align_icp.
struct ModelSubset {
  Points3f points;
  Normals3f normals;
};
[[nodiscard]] ModelSubset model_subset(const TargetModel& model, const std::vector<int>& indices);

}  // namespace superion::recognition
