#include "superion/recognition/detector.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "slice_candidates.h"
#include "stopwatch.h"
#include "superion/recognition/rectify.h"
#include "superion/recognition/symmetry.h"
#include "superion/recognition/visibility.h"

namespace superion::recognition {

namespace {

using detail::Candidate;
using detail::Vertical;
using detail::slice_candidates;

constexpr double kPi = 3.14159265358979323846;

struct Hypothesis {
  RegistrationResult registration;
  double score = -1.0;
};

double score_of(const RegistrationResult& r) { return std::isfinite(r.fitness_m) ? r.inlier_ratio : -1.0; }

// The yaw seeds about the vertical: one for a body of revolution standing on its axis, one
// symmetry period for a discrete symmetry about the vertical, the full turn otherwise.
std::vector<double> yaw_seeds(const Symmetry& symmetry, const Eigen::Matrix3d& R_base, const Eigen::Vector3d& up,
                              int seeds_per_turn) {
  double period = 2.0 * kPi;
  if (symmetry.type != SymmetryType::none) {
    const bool vertical_axis = std::abs((R_base * symmetry.axis).dot(up)) > 0.95;
    if (vertical_axis && symmetry.type == SymmetryType::revolution) return {0.0};
    if (vertical_axis && symmetry.type == SymmetryType::discrete) period /= symmetry.order;
  }
  const int count = std::max(1, static_cast<int>(std::ceil(seeds_per_turn * period / (2.0 * kPi))));
  std::vector<double> yaws;
  for (int k = 0; k < count; ++k) yaws.push_back(period * k / count);
  return yaws;
}

bool same_pose(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b) {
  return (a.translation() - b.translation()).norm() < 0.01 &&
         Eigen::AngleAxisd(a.rotation().transpose() * b.rotation()).angle() < 5.0 * kPi / 180.0;
}

RegistrationResult register_visible(const TargetModel& model, const RegistrationTarget& target,
                                    const Eigen::Isometry3d& T_start, const VisibilityConfig& visibility,
                                    std::size_t max_points, const IcpConfig& icp) {
  const ModelSubset subset = model_subset(model, visible_points(model, T_start, visibility, max_points));
  return align_icp(subset.points, subset.normals, target, T_start, icp);
}

struct Pass {
  bool found = false;
  RegistrationResult best;
  double best_score = -1.0;
  std::vector<Eigen::Vector3d> tried;  // candidate positions registered
};

Pass run_pass(const TargetModel& model, const RecognizerConfig& config, const Points3f& scene,
              const RegistrationTarget& full_scene, const Eigen::Matrix3d& R_rectified_sensor, bool remove_plane,
              const std::vector<Eigen::Vector3d>& already_tried, Detection& d, detail::Stopwatch& clock);

}  // namespace

Detector::Detector(std::shared_ptr<const TargetModel> model, const RecognizerConfig& config)
    : model_(std::move(model)), config_(config) {}

Result<Detection> Detector::detect(const InputCloud& cloud_sensor, const Eigen::Isometry3d& T_robot_sensor) const {
  Detection d;
  detail::Stopwatch clock(d.times);

  // 1. Filter: NaN, range, voxel grid, statistical outliers.
  Result<Points3f> filtered = preprocess(cloud_sensor, config_.preprocess);
  clock.lap("preprocess");
  if (!filtered) return Result<Detection>::error(filtered.error());
  d.scene_points = filtered.value().size();

  // 2. Rectify: the robot's axes, so the seabed normal is along +z or -z.
  const Eigen::Isometry3d T_rectified_from_sensor = T_rectified_sensor(T_robot_sensor);
  const Points3f scene = transformed(filtered.value(), T_rectified_from_sensor);
  clock.lap("rectify");

  // 3. Seabed: a near-horizontal RANSAC plane.
  d.seabed = fit_seabed(scene, config_.seabed);
  if (d.seabed.found) d.seabed_sensor = d.seabed.plane.transformed(T_rectified_from_sensor.inverse());
  clock.lap("seabed");

  // The full cloud's kd-tree, once per cloud: every refinement registers against it.
  const RegistrationTarget full_scene(scene);
  clock.lap("scene_index");

  // 4-5. Slices, registration at their clusters, refinement; again with the floor kept when it is
  // not planar or nothing matched.
  Pass pass;
  if (d.seabed.found) {
    pass = run_pass(*model_, config_, scene, full_scene, T_rectified_from_sensor.rotation(), true, {}, d, clock);
    d.plane_removed = true;
  }
  if (!pass.found && (!d.seabed.found || config_.detection.retry_without_plane_removal)) {
    // Places already registered in the first pass are not registered again.
    const Pass second =
        run_pass(*model_, config_, scene, full_scene, T_rectified_from_sensor.rotation(), false, pass.tried, d, clock);
    if (second.found || second.best_score > pass.best_score) {
      pass = second;
      d.plane_removed = false;
    }
  }

  // 6. Decide.
  d.found = pass.found;
  d.registration = pass.best;
  const Eigen::Vector3d up_rectified = d.seabed.found ? d.seabed.plane.normal : up_from_points(scene);
  d.up_sensor = T_rectified_from_sensor.rotation().transpose() * up_rectified;
  d.T_sensor_model = canonical_pose(T_rectified_from_sensor.inverse() * pass.best.T_target_source, model_->info(),
                                    d.up_sensor);
  if (!d.found) {
    d.reason = pass.best_score < 0.0 ? "no slice of the cloud gave a candidate for the model"
                                     : "no registration passed the acceptance test (best fitness " +
                                           std::to_string(pass.best.fitness_m * 1000.0) + " mm, inlier ratio " +
                                           std::to_string(pass.best.inlier_ratio) + ")";
    if (!d.seabed.found) d.reason += "; seabed: " + d.seabed.reason;
  }
  clock.lap("decide");
  return d;
}

namespace {

// Seeds: at every candidate, every yaw about the vertical, the model's top at the candidate's top
// (the top of an object is what a sensor above it sees best).
std::vector<Eigen::Isometry3d> seed_poses(const TargetModel& model, const std::vector<Candidate>& candidates,
                                          const Vertical& vertical, const Eigen::Matrix3d& R_base,
                                          const std::vector<double>& yaws, const RecognizerConfig& config) {
  const Eigen::Vector3d centroid_model = model.centroid().cast<double>();
  double top_above_centroid = -std::numeric_limits<double>::infinity();  // the same for every yaw
  for (const auto& p : model.points()) {
    top_above_centroid = std::max(top_above_centroid, vertical.up.dot(R_base * (p.cast<double>() - centroid_model)));
  }
  std::vector<Eigen::Isometry3d> seeds;
  for (const Candidate& c : candidates) {
    const double centroid_height = c.top_height - top_above_centroid;
    const Eigen::Vector3d centre = vertical.horizontal(c.position) + vertical.up * (centroid_height - vertical.offset);
    for (const double yaw : yaws) {
      Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
      T.linear() = Eigen::AngleAxisd(yaw, vertical.up).toRotationMatrix() * R_base;
      T.translation() = centre - T.linear() * centroid_model;
      // The cluster holds the visible surface only: put the centroid of the model's visible
      // part, not of the whole model, over it.
      const std::vector<int> seen = visible_points(model, T, config.visibility, config.detection.coarse_model_points);
      if (!seen.empty()) {
        Eigen::Vector3d seen_centre = Eigen::Vector3d::Zero();
        for (const int i : seen) seen_centre += T * model.points()[static_cast<std::size_t>(i)].cast<double>();
        seen_centre /= static_cast<double>(seen.size());
        T.translation() += vertical.horizontal(c.position - seen_centre);
      }
      seeds.push_back(T);
    }
  }
  return seeds;
}

// Coarse registration in two rounds (successive halving): a few iterations from every seed, then
// the best go on to the full coarse schedule. Best first.
std::vector<Hypothesis> coarse_registration(const TargetModel& model, const RegistrationTarget& target,
                                            const std::vector<Eigen::Isometry3d>& seeds, const RecognizerConfig& config) {
  const DetectionConfig& cfg = config.detection;
  IcpConfig first_round = cfg.coarse_icp;
  first_round.max_iterations = std::min(cfg.coarse_icp.max_iterations, cfg.coarse_first_round_iterations);
  std::vector<Hypothesis> hypotheses;
  for (const auto& T_seed : seeds) {
    Hypothesis h;
    h.registration = register_visible(model, target, T_seed, config.visibility, cfg.coarse_model_points, first_round);
    h.score = score_of(h.registration);
    hypotheses.push_back(h);
  }
  const auto by_score = [](const Hypothesis& a, const Hypothesis& b) { return a.score > b.score; };
  std::stable_sort(hypotheses.begin(), hypotheses.end(), by_score);
  if (hypotheses.size() > cfg.coarse_survivors) hypotheses.resize(cfg.coarse_survivors);
  for (Hypothesis& h : hypotheses) {
    if (h.score < 0.0) continue;
    h.registration = register_visible(model, target, h.registration.T_target_source, config.visibility,
                                      cfg.coarse_model_points, cfg.coarse_icp);
    h.score = score_of(h.registration);
  }
  std::stable_sort(hypotheses.begin(), hypotheses.end(), by_score);
  return hypotheses;
}

// Refinement on the full cloud of the best distinct hypotheses, twice each (the visible part is
// recomputed at the improved pose); an accepted one beats any rejected one, then the higher
// inlier ratio wins.
Pass refine(const TargetModel& model, const RegistrationTarget& full_scene, const std::vector<Hypothesis>& hypotheses,
            const RecognizerConfig& config) {
  const DetectionConfig& cfg = config.detection;
  Pass pass;
  std::vector<Eigen::Isometry3d> refined_from;
  for (const Hypothesis& h : hypotheses) {
    if (refined_from.size() >= cfg.refined_hypotheses || h.score < 0.0) break;
    const bool duplicate = std::any_of(refined_from.begin(), refined_from.end(), [&](const Eigen::Isometry3d& T) {
      return same_pose(T, h.registration.T_target_source);
    });
    if (duplicate) continue;
    refined_from.push_back(h.registration.T_target_source);
    RegistrationResult r = register_visible(model, full_scene, h.registration.T_target_source, config.visibility,
                                            cfg.fine_model_points, cfg.fine_icp);
    // Far below the acceptance after one round (half the inlier ratio needed): not worth another.
    if (score_of(r) >= 0.5 * config.acceptance.min_inlier_ratio) {
      r = register_visible(model, full_scene, r.T_target_source, config.visibility, cfg.fine_model_points, cfg.fine_icp);
    }
    const double score = score_of(r);
    const bool accepted = config.acceptance.accepts(r);
    if ((accepted && !pass.found) || (accepted == pass.found && score > pass.best_score)) {
      pass.found = accepted;
      pass.best = r;
      pass.best_score = score;
    }
    if (accepted && score >= cfg.refine_stop_inlier_ratio) break;  // nothing left to win
  }
  return pass;
}

Pass run_pass(const TargetModel& model, const RecognizerConfig& config, const Points3f& scene,
              const RegistrationTarget& full_scene, const Eigen::Matrix3d& R_rectified_sensor, bool remove_plane,
              const std::vector<Eigen::Vector3d>& already_tried, Detection& d, detail::Stopwatch& clock) {
  ++d.passes;
  // The vertical: the seabed's normal, or the rectified z axis signed away from the floor.
  Vertical vertical;
  if (d.seabed.found) {
    vertical.up = d.seabed.plane.normal;
    vertical.offset = d.seabed.plane.offset_m;
  } else {
    vertical.up = up_from_points(scene);
  }
  // What stands on the floor, its heights, its slices and their candidates.
  const Points3f objects =
      remove_plane ? points_above(scene, d.seabed.plane, config.detection.object_min_height_m) : Points3f{};
  const Points3f& standing = remove_plane ? objects : scene;
  std::vector<float> heights(standing.size());
  for (std::size_t i = 0; i < standing.size(); ++i) {
    heights[i] = static_cast<float>(vertical.height(standing[i].cast<double>()));
  }
  const std::vector<HeightSlice> slices = slice_by_height(heights, config.slices);
  std::vector<Candidate> candidates =
      slice_candidates(standing, heights, slices, config.detection, model.diameter_m(), vertical);
  const double merge_distance = config.detection.candidate_merge_factor * model.diameter_m();
  candidates.erase(std::remove_if(candidates.begin(), candidates.end(),
                                  [&](const Candidate& c) {
                                    return std::any_of(already_tried.begin(), already_tried.end(), [&](const Eigen::Vector3d& p) {
                                      return vertical.horizontal(p - c.position).norm() < merge_distance;
                                    });
                                  }),
                   candidates.end());
  d.slices += slices.size();
  d.candidates += candidates.size();
  clock.lap("slices");
  if (candidates.empty()) return Pass{};

  // The model's base orientation: its up axis on the vertical, or (a view without one) the
  // sensor's own orientation; the yaw seeds turn it about the vertical.
  const Eigen::Matrix3d R_base =
      model.info().up_axis ? Eigen::Quaterniond::FromTwoVectors(*model.info().up_axis, vertical.up).toRotationMatrix()
                           : R_rectified_sensor;
  const std::vector<double> yaws = yaw_seeds(model.info().symmetry, R_base, vertical.up, config.detection.yaw_seeds);
  const std::vector<Eigen::Isometry3d> seeds = seed_poses(model, candidates, vertical, R_base, yaws, config);
  d.hypotheses += seeds.size();

  // Coarse on what stands on the floor, fine on the full cloud.
  const RegistrationTarget object_target = remove_plane ? RegistrationTarget(objects) : RegistrationTarget();
  const std::vector<Hypothesis> hypotheses =
      coarse_registration(model, remove_plane ? object_target : full_scene, seeds, config);
  clock.lap("coarse_registration");
  Pass pass = refine(model, full_scene, hypotheses, config);
  for (const Candidate& c : candidates) pass.tried.push_back(c.position);
  clock.lap("refinement");
  return pass;
}

}  // namespace
}  // namespace superion::recognition
