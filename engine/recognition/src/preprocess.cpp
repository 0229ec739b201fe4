#include "superion/recognition/preprocess.h"

#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <string>

#include "config_check.h"
#include "superion/recognition/kdtree.h"
#include "superion/recognition/voxel_grid.h"

namespace superion::recognition {

void PreprocessConfig::validate() const {
  detail::require_in_range("preprocess.min_range_m", min_range_m, 0.0, 1000.0);
  detail::require_in_range("preprocess.max_range_m", max_range_m, min_range_m, 1000.0);
  detail::require_positive_up_to("preprocess.voxel_size_m", voxel_size_m, 1.0);
  detail::require_in_range("preprocess.outlier_neighbours", outlier_neighbours, 0, KdTree3f::kMaxNeighbours - 1);
  detail::require_in_range("preprocess.outlier_stddev_multiplier", outlier_stddev_multiplier, 0.0, 100.0);
  detail::require_in_range("preprocess.max_voxels", static_cast<double>(max_voxels), 1000.0, 1e8);
  detail::require_in_range("preprocess.min_points", static_cast<double>(min_points), 1.0, 1e7);
}

Points3f finite_points_in_sphere(const InputCloud& cloud, const Eigen::Vector3f& centre_m, float radius_m) {
  Points3f out;
  const float r2 = radius_m * radius_m;
  for (const auto& p : cloud.points) {
    const float dx = p.x - centre_m.x();
    const float dy = p.y - centre_m.y();
    const float dz = p.z - centre_m.z();
    // NaN compares false: NaN points never pass.
    if (dx * dx + dy * dy + dz * dz <= r2) out.emplace_back(p.x, p.y, p.z);
  }
  return out;
}

std::vector<std::uint8_t> image_outlier_mask(const InputCloud& cloud, double stddev_multiplier) {
  const auto w = static_cast<std::ptrdiff_t>(cloud.width);
  const auto h = static_cast<std::ptrdiff_t>(cloud.height);
  std::vector<std::uint8_t> keep(cloud.size(), 0);
  if (w * h != static_cast<std::ptrdiff_t>(cloud.size()) || w < 3 || h < 3) return keep;
  const auto finite = [](const pcl::PointXYZ& p) { return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z); };
  // Mean distance to the finite ones of the 8 pixel neighbours, over the range: the pixel grid
  // spreads with range, the ratio does not. -1 for a point without any finite neighbour.
  std::vector<float> statistic(cloud.size(), -1.0F);
  double sum = 0.0;
  double sum_sq = 0.0;
  std::size_t n = 0;
  for (std::ptrdiff_t v = 0; v < h; ++v) {
    for (std::ptrdiff_t u = 0; u < w; ++u) {
      const auto i = static_cast<std::size_t>(v * w + u);
      const pcl::PointXYZ& p = cloud.points[i];
      if (!finite(p)) continue;
      float acc = 0.0F;
      int count = 0;
      for (std::ptrdiff_t dv = -1; dv <= 1; ++dv) {
        for (std::ptrdiff_t du = -1; du <= 1; ++du) {
          if ((du == 0 && dv == 0) || u + du < 0 || u + du >= w || v + dv < 0 || v + dv >= h) continue;
          const pcl::PointXYZ& q = cloud.points[static_cast<std::size_t>((v + dv) * w + u + du)];
          if (!finite(q)) continue;
          acc += std::sqrt((p.x - q.x) * (p.x - q.x) + (p.y - q.y) * (p.y - q.y) + (p.z - q.z) * (p.z - q.z));
          ++count;
        }
      }
      const float range = std::sqrt(p.x * p.x + p.y * p.y + p.z * p.z);
      if (count == 0 || !(range > 0.0F)) continue;
      const float m = acc / static_cast<float>(count) / range;
      statistic[i] = m;
      sum += m;
      sum_sq += static_cast<double>(m) * m;
      ++n;
    }
  }
  if (n == 0) return keep;
  const double mean = sum / static_cast<double>(n);
  const double stddev = std::sqrt(std::max(0.0, sum_sq / static_cast<double>(n) - mean * mean));
  const auto limit = static_cast<float>(mean + stddev_multiplier * stddev);
  for (std::size_t i = 0; i < keep.size(); ++i) keep[i] = statistic[i] >= 0.0F && statistic[i] <= limit ? 1 : 0;
  return keep;
}

Points3f remove_statistical_outliers(const Points3f& points, int neighbours, double stddev_multiplier) {
  if (neighbours <= 0 || points.size() <= static_cast<std::size_t>(neighbours) + 1) return points;
  const KdTree3f tree(points);
  std::vector<float> mean_distance(points.size());
  int ids[KdTree3f::kMaxNeighbours];
  float d2[KdTree3f::kMaxNeighbours];
  double sum = 0.0;
  double sum_sq = 0.0;
  for (std::size_t i = 0; i < points.size(); ++i) {
    // k + 1: the point itself comes first, at distance 0.
    const int found = tree.nearest_k(points[i], neighbours + 1, ids, d2);
    double acc = 0.0;
    for (int j = 1; j < found; ++j) acc += std::sqrt(static_cast<double>(d2[j]));
    const double m = found > 1 ? acc / (found - 1) : 0.0;
    mean_distance[i] = static_cast<float>(m);
    sum += m;
    sum_sq += m * m;
  }
  const double n = static_cast<double>(points.size());
  const double mean = sum / n;
  const double stddev = std::sqrt(std::max(0.0, sum_sq / n - mean * mean));
  const double limit = mean + stddev_multiplier * stddev;
  Points3f out;
  out.reserve(points.size());
  for (std::size_t i = 0; i < points.size(); ++i) {
    if (mean_distance[i] <= limit) out.push_back(points[i]);
  }
  return out;
}

Result<Points3f> preprocess(const InputCloud& cloud, const PreprocessConfig& config, PreprocessStats* stats) {
  PreprocessStats local;
  PreprocessStats& s = stats != nullptr ? *stats : local;
  s = PreprocessStats{};
  s.input_points = cloud.size();
  if (cloud.empty()) return Result<Points3f>::error("the cloud is empty");

  // An organised cloud: the statistical filter on its pixel grid first, then NaN removal, range
  // crop and voxel grid in one pass. Otherwise the filter runs on the voxels (k nearest).
  const bool organised = cloud.height > 1 && static_cast<std::size_t>(cloud.width) * cloud.height == cloud.size();
  const bool filter_image = organised && config.outlier_neighbours > 0;
  const std::vector<std::uint8_t> keep =
      filter_image ? image_outlier_mask(cloud, config.outlier_stddev_multiplier) : std::vector<std::uint8_t>{};
  double voxel = config.voxel_size_m;
  CloudCounts counts;
  Points3f voxels = voxel_downsample(cloud, static_cast<float>(voxel), static_cast<float>(config.min_range_m),
                                     static_cast<float>(config.max_range_m), &counts, filter_image ? &keep : nullptr);
  s.finite_points = counts.finite;
  s.in_range_points = counts.in_range;
  if (counts.finite == 0) return Result<Points3f>::error("the cloud has no finite point (all NaN or infinite)");
  if (counts.in_range < config.min_points) {
    return Result<Points3f>::error("only " + std::to_string(counts.in_range) + " finite points within " +
                                   std::to_string(config.min_range_m) + ".." + std::to_string(config.max_range_m) +
                                   " m (at least " + std::to_string(config.min_points) + " needed)");
  }
  // Bounded work whatever the input: a cloud spread over a huge volume gets a coarser grid.
  while (voxels.size() > config.max_voxels) {
    // A surface's voxel count falls with the square of the voxel size: aim just under the limit.
    const double ratio = static_cast<double>(voxels.size()) / static_cast<double>(config.max_voxels);
    voxel *= std::max(1.5, 1.1 * std::sqrt(ratio));
    voxels = voxel_downsample(voxels, static_cast<float>(voxel));
  }
  s.voxel_size_used_m = voxel;
  s.voxel_points = voxels.size();

  Points3f out = filter_image ? std::move(voxels)
                              : remove_statistical_outliers(voxels, config.outlier_neighbours,
                                                            config.outlier_stddev_multiplier);
  s.output_points = out.size();
  if (out.size() < config.min_points) {
    return Result<Points3f>::error("only " + std::to_string(out.size()) + " points left after filtering (at least " +
                                   std::to_string(config.min_points) + " needed)");
  }
  return out;
}

}  // namespace superion::recognition
