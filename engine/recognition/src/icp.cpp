#include "superion/recognition/icp.h"

#include <Eigen/Cholesky>
#include <Eigen/SVD>
#include <algorithm>
#include <cmath>

#include "config_check.h"

namespace superion::recognition {

namespace {

constexpr double kPi = 3.14159265358979323846;

struct Correspondence {
  int source = 0;
  int target = 0;
  float distance_sq = 0.0F;
};

void find_correspondences(const Points3f& source, const RegistrationTarget& target, const Eigen::Isometry3d& T,
                          float max_distance, std::vector<Correspondence>& out) {
  out.clear();
  const Eigen::Matrix3f R = T.linear().cast<float>();
  const Eigen::Vector3f t = T.translation().cast<float>();
  for (std::size_t i = 0; i < source.size(); ++i) {
    int j = 0;
    float d2 = 0.0F;
    if (target.tree().nearest(R * source[i] + t, max_distance, j, d2)) {
      out.push_back({static_cast<int>(i), j, d2});
    }
  }
}

void trim(std::vector<Correspondence>& corr, double trim_fraction) {
  const auto keep = static_cast<std::size_t>(std::ceil(static_cast<double>(corr.size()) * (1.0 - trim_fraction)));
  if (keep >= corr.size() || keep < 3) return;
  std::nth_element(corr.begin(), corr.begin() + static_cast<std::ptrdiff_t>(keep), corr.end(),
                   [](const Correspondence& a, const Correspondence& b) { return a.distance_sq < b.distance_sq; });
  corr.resize(keep);
}

Eigen::Matrix3d skew(const Eigen::Vector3d& v) {
  Eigen::Matrix3d S;
  S << 0.0, -v.z(), v.y(), v.z(), 0.0, -v.x(), -v.y(), v.x(), 0.0;
  return S;
}

// Arun et al. 1987: the rotation from the SVD of the cross-covariance of the centred sets.
Eigen::Isometry3d point_to_point_step(const Points3f& source, const RegistrationTarget& target,
                                      const Eigen::Isometry3d& T, const std::vector<Correspondence>& corr) {
  Eigen::Vector3d mp = Eigen::Vector3d::Zero();
  Eigen::Vector3d mq = Eigen::Vector3d::Zero();
  for (const auto& c : corr) {
    mp += T * source[static_cast<std::size_t>(c.source)].cast<double>();
    mq += target.points()[static_cast<std::size_t>(c.target)].cast<double>();
  }
  const double n = static_cast<double>(corr.size());
  mp /= n;
  mq /= n;
  Eigen::Matrix3d H = Eigen::Matrix3d::Zero();
  for (const auto& c : corr) {
    const Eigen::Vector3d p = T * source[static_cast<std::size_t>(c.source)].cast<double>() - mp;
    const Eigen::Vector3d q = target.points()[static_cast<std::size_t>(c.target)].cast<double>() - mq;
    H += p * q.transpose();
  }
  const Eigen::JacobiSVD<Eigen::Matrix3d> svd(H, Eigen::ComputeFullU | Eigen::ComputeFullV);
  Eigen::Matrix3d D = Eigen::Matrix3d::Identity();
  D(2, 2) = (svd.matrixV() * svd.matrixU().transpose()).determinant() < 0.0 ? -1.0 : 1.0;
  Eigen::Isometry3d step = Eigen::Isometry3d::Identity();
  step.linear() = svd.matrixV() * D * svd.matrixU().transpose();
  step.translation() = mq - step.linear() * mp;
  return step;
}

// One Gauss-Newton step on r_i = n_i' . (p_i' - q_i) with p' = T p, n' = R n. For a left update
// (w, v): p'' = p' + w x p' + v, n'' = n' + w x n', so dr/dw = q x n' and dr/dv = n'.
//
// With point_weight > 0 the point-to-point residual e_i = p_i' - q_i is added with that weight
// (de/dw = -[p']x, de/dv = I): the tangential pull that keeps a box from sliding along its
// length when only its faces, not its ends, are seen.
Eigen::Isometry3d point_to_plane_step(const Points3f& source, const Normals3f& normals,
                                      const RegistrationTarget& target, const Eigen::Isometry3d& T,
                                      const std::vector<Correspondence>& corr, double point_weight) {
  Eigen::Matrix<double, 6, 6> H = Eigen::Matrix<double, 6, 6>::Zero();
  Eigen::Matrix<double, 6, 1> g = Eigen::Matrix<double, 6, 1>::Zero();
  const Eigen::Matrix3d R = T.linear();
  for (const auto& c : corr) {
    const Eigen::Vector3d p = T * source[static_cast<std::size_t>(c.source)].cast<double>();
    const Eigen::Vector3d n = R * normals[static_cast<std::size_t>(c.source)].cast<double>();
    const Eigen::Vector3d q = target.points()[static_cast<std::size_t>(c.target)].cast<double>();
    Eigen::Matrix<double, 6, 1> J;
    J << q.cross(n), n;
    const double r = n.dot(p - q);
    H.selfadjointView<Eigen::Upper>().rankUpdate(J);
    g += J * r;
    if (point_weight > 0.0) {
      const Eigen::Vector3d e = p - q;
      Eigen::Matrix<double, 3, 6> Jp;
      Jp << -skew(p), Eigen::Matrix3d::Identity();
      H.selfadjointView<Eigen::Upper>().rankUpdate(Jp.transpose(), point_weight);
      g += point_weight * Jp.transpose() * e;
    }
  }
  // A plane or a cylinder leaves directions unconstrained: a small damping keeps them still.
  const Eigen::Matrix<double, 6, 6> Hf = H.selfadjointView<Eigen::Upper>();
  const double damping = 1e-4 * std::max(Hf.trace(), 1e-12) / 6.0;
  const Eigen::Matrix<double, 6, 1> delta =
      -(Hf + damping * Eigen::Matrix<double, 6, 6>::Identity()).ldlt().solve(g);
  Eigen::Isometry3d step = Eigen::Isometry3d::Identity();
  const Eigen::Vector3d w = delta.head<3>();
  const double angle = w.norm();
  if (angle > 0.0 && std::isfinite(angle)) step.linear() = Eigen::AngleAxisd(angle, w / angle).toRotationMatrix();
  if (delta.tail<3>().allFinite()) step.translation() = delta.tail<3>();
  return step;
}

// How far a step moves the matched source points, RMS: rotation and translation in one number.
double rms_displacement(const Points3f& source, const Eigen::Isometry3d& T, const Eigen::Isometry3d& step,
                        const std::vector<Correspondence>& corr) {
  const Eigen::Matrix3d D = step.linear() - Eigen::Matrix3d::Identity();
  double sum = 0.0;
  for (const auto& c : corr) {
    const Eigen::Vector3d p = T * source[static_cast<std::size_t>(c.source)].cast<double>();
    sum += (D * p + step.translation()).squaredNorm();
  }
  return std::sqrt(sum / static_cast<double>(corr.size()));
}

}  // namespace

void IcpConfig::validate(const std::string& section) const {
  detail::require_in_range(section + ".max_iterations", max_iterations, 1, 10000);
  detail::require_positive_up_to(section + ".initial_correspondence_distance_m", initial_correspondence_distance_m, 10.0);
  detail::require_positive_up_to(section + ".final_correspondence_distance_m", final_correspondence_distance_m,
                                 initial_correspondence_distance_m);
  detail::require_positive_up_to(section + ".correspondence_distance_decay", correspondence_distance_decay, 1.0);
  detail::require_in_range(section + ".schedule_settle_fraction", schedule_settle_fraction, 0.0, 1e6);
  detail::require_in_range(section + ".trim_fraction", trim_fraction, 0.0, 0.9);
  detail::require_in_range(section + ".point_weight", point_weight, 0.0, 100.0);
  detail::require_in_range(section + ".translation_tolerance_m", translation_tolerance_m, 0.0, 1.0);
  detail::require_in_range(section + ".rotation_tolerance_deg", rotation_tolerance_deg, 0.0, 90.0);
  detail::require_positive_up_to(section + ".inlier_distance_m", inlier_distance_m, 10.0);
}

FitQuality evaluate_fit(const Points3f& source, const RegistrationTarget& target,
                        const Eigen::Isometry3d& T_target_source, double max_distance_m, double inlier_distance_m) {
  FitQuality q;
  if (source.empty() || target.empty()) return q;
  const Eigen::Matrix3f R = T_target_source.linear().cast<float>();
  const Eigen::Vector3f t = T_target_source.translation().cast<float>();
  const auto gate = static_cast<float>(std::max(max_distance_m, inlier_distance_m));
  const double max2 = max_distance_m * max_distance_m;
  const double in2 = inlier_distance_m * inlier_distance_m;
  double sum = 0.0;
  std::size_t counted = 0;
  for (const auto& p : source) {
    int j = 0;
    float d2 = 0.0F;
    if (!target.tree().nearest(R * p + t, gate, j, d2)) continue;
    if (d2 <= max2) {
      sum += d2;
      ++counted;
    }
    if (d2 <= in2) ++q.num_inliers;
  }
  if (counted > 0) q.fitness_m = std::sqrt(sum / static_cast<double>(counted));
  q.inlier_ratio = static_cast<double>(q.num_inliers) / static_cast<double>(source.size());
  return q;
}

RegistrationResult align_icp(const Points3f& source, const Normals3f& source_normals, const RegistrationTarget& target,
                             const Eigen::Isometry3d& T_target_source_initial, const IcpConfig& config) {
  RegistrationResult result;
  result.T_target_source = T_target_source_initial;
  result.num_source_points = source.size();
  if (source.empty() || target.empty()) return result;

  const bool plane = config.metric == IcpMetric::point_to_plane && source_normals.size() == source.size();
  const double rotation_tolerance_rad = config.rotation_tolerance_deg * kPi / 180.0;
  Eigen::Isometry3d T = T_target_source_initial;
  std::vector<Correspondence> corr;
  corr.reserve(source.size());
  double max_distance = config.initial_correspondence_distance_m;

  for (int iteration = 0; iteration < config.max_iterations; ++iteration) {
    find_correspondences(source, target, T, static_cast<float>(max_distance), corr);
    trim(corr, config.trim_fraction);
    if (corr.size() < 6) break;  // nothing to register to
    const Eigen::Isometry3d step = plane ? point_to_plane_step(source, source_normals, target, T, corr, config.point_weight)
                                         : point_to_point_step(source, target, T, corr);
    const double shift = rms_displacement(source, T, step, corr);
    T = step * T;
    result.iterations = iteration + 1;
    result.num_correspondences = corr.size();

    // Converged at the final gate when the step moved the points (RMS) and turned them less than
    // the tolerances. (The step's own translation would include the lever arm of its rotation
    // about the sensor's origin, metres away.)
    const double turned = Eigen::AngleAxisd(step.rotation()).angle();
    const bool final_gate = max_distance <= config.final_correspondence_distance_m * (1.0 + 1e-9);
    if (final_gate && shift < config.translation_tolerance_m && turned < rotation_tolerance_rad) {
      result.converged = true;
      break;
    }
    // The gate tightens once the pose has settled under the current one: the step moved the
    // points by less than settle_fraction of it. Tightening earlier loses the correspondences
    // that still pull along weakly constrained directions (a box sliding along its length).
    if (shift < config.schedule_settle_fraction * max_distance) {
      max_distance = std::max(config.final_correspondence_distance_m, max_distance * config.correspondence_distance_decay);
    }
  }

  // Re-orthonormalise: many small float steps drift.
  const Eigen::Quaterniond rotation(T.rotation());
  T.linear() = rotation.normalized().toRotationMatrix();
  result.T_target_source = T;
  const FitQuality quality =
      evaluate_fit(source, target, T, config.final_correspondence_distance_m, config.inlier_distance_m);
  result.fitness_m = quality.fitness_m;
  result.inlier_ratio = quality.inlier_ratio;
  result.num_inliers = quality.num_inliers;
  return result;
}

}  // namespace superion::recognition
