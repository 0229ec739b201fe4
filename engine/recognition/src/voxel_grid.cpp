#include "superion/recognition/voxel_grid.h"

#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <cmath>

#include "voxel_hash.h"

namespace superion::recognition {

namespace {

// Voxel -> output index; sums kept per output point in order of first appearance, so the output
// follows the input's order (an organised cloud's image order stays spatially coherent).
class VoxelAccumulator {
 public:
  VoxelAccumulator(std::size_t points, float voxel_size_m) : inverse_(1.0F / voxel_size_m), index_(points / 16) {
    sums_.reserve(points / 8 + 16);
  }

  void add(const Eigen::Vector3f& p) {
    detail::VoxelCoords c{};
    if (!detail::voxel_coords(p, inverse_, c)) return;
    // Neighbouring points of an organised cloud mostly share a voxel: skip the hash for them.
    const std::uint64_t key = detail::voxel_key(c);
    if (key != last_key_) {
      bool inserted = false;
      last_ = index_.find_or_insert(key, static_cast<std::int32_t>(sums_.size()), inserted);
      if (inserted) sums_.push_back({Eigen::Vector3d::Zero(), 0});
      last_key_ = key;
    }
    Sum& s = sums_[static_cast<std::size_t>(last_)];
    s.sum += p.cast<double>();
    ++s.count;
  }

  [[nodiscard]] Points3f centroids() const {
    Points3f out;
    out.reserve(sums_.size());
    for (const auto& s : sums_) out.emplace_back((s.sum / static_cast<double>(s.count)).cast<float>());
    return out;
  }

 private:
  struct Sum {
    Eigen::Vector3d sum;
    std::uint32_t count;
  };
  float inverse_;
  detail::VoxelIndex index_;
  std::vector<Sum> sums_;
  std::uint64_t last_key_ = ~std::uint64_t{0};
  std::int32_t last_ = -1;
};

}  // namespace

Points3f voxel_downsample(const Points3f& points, float voxel_size_m) {
  if (points.empty() || !(voxel_size_m > 0.0F)) return {};
  VoxelAccumulator grid(points.size(), voxel_size_m);
  for (const auto& p : points) grid.add(p);
  return grid.centroids();
}

Points3f voxel_downsample(const InputCloud& cloud, float voxel_size_m, float min_range_m, float max_range_m,
                          CloudCounts* counts, const std::vector<std::uint8_t>* keep) {
  CloudCounts local;
  CloudCounts& n = counts != nullptr ? *counts : local;
  n = CloudCounts{};
  if (cloud.empty() || !(voxel_size_m > 0.0F)) return {};
  VoxelAccumulator grid(cloud.size(), voxel_size_m);
  const float lo2 = min_range_m * min_range_m;
  const float hi2 = max_range_m * max_range_m;
  const bool masked = keep != nullptr && keep->size() == cloud.size();
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    const auto& p = cloud.points[i];
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z)) continue;
    ++n.finite;
    const float r2 = p.x * p.x + p.y * p.y + p.z * p.z;
    if (r2 < lo2 || r2 > hi2) continue;
    ++n.in_range;
    if (masked && (*keep)[i] == 0) continue;
    grid.add(Eigen::Vector3f(p.x, p.y, p.z));
  }
  return grid.centroids();
}

}  // namespace superion::recognition
