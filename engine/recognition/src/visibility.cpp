#include "superion/recognition/visibility.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "config_check.h"

namespace superion::recognition {

namespace {
constexpr double kPi = 3.14159265358979323846;
constexpr int kMaxBinsPerSide = 512;
constexpr std::size_t kPrefixPerPoint = 8;  // model points looked at per visible point wanted
}  // namespace

void VisibilityConfig::validate() const {
  detail::require_in_range("visibility.max_view_angle_deg", max_view_angle_deg, 0.0, 180.0);
  detail::require_positive_up_to("visibility.depth_tolerance_m", depth_tolerance_m, 1.0);
  detail::require_positive_up_to("visibility.bin_size_factor", bin_size_factor, 100.0);
}

std::vector<int> visible_points(const TargetModel& model, const Eigen::Isometry3d& T_frame_model,
                                const VisibilityConfig& config, std::size_t max_points) {
  std::vector<int> out;
  const auto& points = model.points();
  if (model.info().surface == ModelSurface::view) {
    const std::size_t count = std::min(points.size(), max_points);
    out.resize(count);
    for (std::size_t i = 0; i < count; ++i) out[i] = static_cast<int>(i);
    return out;
  }

  // Model points are in random order: a prefix is a uniform subsample. A few visible points need
  // only a prefix of the model, with bins as coarse as that prefix is sparse.
  const std::size_t n = std::min(points.size(), std::max<std::size_t>(2000, kPrefixPerPoint * max_points));
  const double spacing = model.spacing_m() * std::sqrt(static_cast<double>(points.size()) / static_cast<double>(n));

  const Eigen::Matrix3f R = T_frame_model.linear().cast<float>();
  const Eigen::Vector3f t = T_frame_model.translation().cast<float>();
  const Eigen::Vector3f centre = R * model.centroid() + t;
  const float range = centre.norm();
  if (!(range > 1e-6F)) return out;  // the sensor is inside the model: nothing sensible to see

  // Direction bins on the plane perpendicular to the line of sight to the centroid.
  const Eigen::Vector3f axis = centre / range;
  const Eigen::Vector3f e1 = axis.unitOrthogonal();
  const Eigen::Vector3f e2 = axis.cross(e1);
  const auto bin = static_cast<float>(config.bin_size_factor * spacing) / range;
  const float half_extent = static_cast<float>(0.5 * model.diameter_m()) / std::max(range * 0.5F, 1e-3F) + bin;
  const int side = std::clamp(static_cast<int>(std::ceil(2.0F * half_extent / bin)), 1, kMaxBinsPerSide);
  const float scale = static_cast<float>(side) / (2.0F * half_extent);
  const auto cos_limit = static_cast<float>(std::cos(config.max_view_angle_deg * kPi / 180.0));

  std::vector<float> range_of(n, -1.0F);
  std::vector<int> bin_of(n, -1);
  std::vector<float> nearest(static_cast<std::size_t>(side * side), std::numeric_limits<float>::max());
  for (std::size_t i = 0; i < n; ++i) {
    const Eigen::Vector3f p = R * points[i] + t;
    const float r = p.norm();
    if (!(r > 1e-6F)) continue;
    const Eigen::Vector3f normal = R * model.normals()[i];
    if (-normal.dot(p) < cos_limit * r) continue;  // facing away, or too oblique
    const float along = p.dot(axis);
    if (along <= 0.0F) continue;
    const int u = static_cast<int>((p.dot(e1) / along + half_extent) * scale);
    const int v = static_cast<int>((p.dot(e2) / along + half_extent) * scale);
    if (u < 0 || v < 0 || u >= side || v >= side) continue;
    const int b = v * side + u;
    bin_of[i] = b;
    range_of[i] = r;
    nearest[static_cast<std::size_t>(b)] = std::min(nearest[static_cast<std::size_t>(b)], r);
  }
  const auto tolerance = static_cast<float>(config.depth_tolerance_m * spacing / model.spacing_m());
  for (std::size_t i = 0; i < n && out.size() < max_points; ++i) {
    if (bin_of[i] < 0) continue;
    if (range_of[i] <= nearest[static_cast<std::size_t>(bin_of[i])] + tolerance) out.push_back(static_cast<int>(i));
  }
  return out;
}

ModelSubset model_subset(const TargetModel& model, const std::vector<int>& indices) {
  ModelSubset s;
  s.points.reserve(indices.size());
  s.normals.reserve(indices.size());
  for (const int i : indices) {
    s.points.push_back(model.points()[static_cast<std::size_t>(i)]);
    s.normals.push_back(model.normals()[static_cast<std::size_t>(i)]);
  }
  return s;
}

}  // namespace superion::recognition
