#include "superion/recognition/tracker.h"

#include "stopwatch.h"
#include "superion/recognition/preprocess.h"
#include "superion/recognition/visibility.h"
#include "superion/recognition/voxel_grid.h"

namespace superion::recognition {

Tracker::Tracker(std::shared_ptr<const TargetModel> model, const RecognizerConfig& config)
    : model_(std::move(model)), config_(config) {}

TrackStep Tracker::track(const InputCloud& cloud_sensor, const Eigen::Isometry3d& T_sensor_model_predicted) const {
  TrackStep step;
  step.T_sensor_model = T_sensor_model_predicted;
  detail::Stopwatch clock(step.times);
  const TargetModel& model = *model_;
  const TrackingConfig& cfg = config_.tracking;

  // 1. Crop: the cloud's finite points around the predicted centre, on the voxel grid.
  const Eigen::Vector3f centre = (T_sensor_model_predicted * model.centroid().cast<double>()).cast<float>();
  const auto radius = static_cast<float>(0.5 * model.diameter_m() + cfg.crop_margin_m);
  const Points3f near = finite_points_in_sphere(cloud_sensor, centre, radius);
  const RegistrationTarget target(voxel_downsample(near, static_cast<float>(cfg.voxel_size_m)));
  step.scene_points = target.size();
  clock.lap("crop");
  if (target.size() < cfg.min_scene_points) {
    step.reason = "only " + std::to_string(target.size()) + " points near the predicted pose";
    return step;
  }

  // 2. Register the visible part of the model from the prediction; once more with the part
  // visible at the new pose when the pose moved enough to change it.
  ModelSubset subset =
      model_subset(model, visible_points(model, T_sensor_model_predicted, config_.visibility, cfg.model_points));
  RegistrationResult r = align_icp(subset.points, subset.normals, target, T_sensor_model_predicted, cfg.icp);
  const Eigen::Isometry3d moved = T_sensor_model_predicted.inverse() * r.T_target_source;
  if (moved.translation().norm() > cfg.revisit_translation_m ||
      Eigen::AngleAxisd(moved.rotation()).angle() > cfg.revisit_rotation_deg * 3.14159265358979323846 / 180.0) {
    subset = model_subset(model, visible_points(model, r.T_target_source, config_.visibility, cfg.model_points));
    r = align_icp(subset.points, subset.normals, target, r.T_target_source, cfg.icp);
  }
  clock.lap("registration");

  // 3. Decide.
  step.registration = r;
  step.T_sensor_model = r.T_target_source;
  step.ok = config_.acceptance.accepts(r);
  if (!step.ok) {
    step.reason = "registration rejected (fitness " + std::to_string(r.fitness_m * 1000.0) + " mm, inlier ratio " +
                  std::to_string(r.inlier_ratio) + ")";
  }
  clock.lap("decide");
  return step;
}

}  // namespace superion::recognition
