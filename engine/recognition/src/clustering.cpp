#include "superion/recognition/clustering.h"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "voxel_hash.h"

namespace superion::recognition {

namespace {

std::int32_t find_root(std::vector<std::int32_t>& parent, std::int32_t i) {
  while (parent[static_cast<std::size_t>(i)] != i) {
    parent[static_cast<std::size_t>(i)] = parent[static_cast<std::size_t>(parent[static_cast<std::size_t>(i)])];
    i = parent[static_cast<std::size_t>(i)];
  }
  return i;
}

}  // namespace

std::vector<std::vector<int>> horizontal_clusters(const Points3f& points, const std::vector<int>& subset,
                                                  const Eigen::Vector3d& up, float cell_m, std::size_t min_size) {
  std::vector<std::vector<int>> clusters;
  if (subset.empty() || !(cell_m > 0.0F) || !(up.norm() > 0.0)) return clusters;
  const Eigen::Vector3f u = up.normalized().cast<float>();
  const Eigen::Vector3f e1 = u.unitOrthogonal();
  const Eigen::Vector3f e2 = u.cross(e1);
  const float inverse = 1.0F / cell_m;

  // 1. Cells of the points (a cell's key holds its two horizontal coordinates).
  detail::VoxelIndex index(subset.size() / 4);
  std::vector<detail::VoxelCoords> cells;
  std::vector<std::int32_t> cell_of(subset.size(), -1);
  for (std::size_t k = 0; k < subset.size(); ++k) {
    const Eigen::Vector3f& p = points[static_cast<std::size_t>(subset[k])];
    detail::VoxelCoords c{};
    if (!detail::voxel_coords(Eigen::Vector3f(p.dot(e1), p.dot(e2), 0.0F), inverse, c)) continue;
    bool inserted = false;
    cell_of[k] = index.find_or_insert(detail::voxel_key(c), static_cast<std::int32_t>(cells.size()), inserted);
    if (inserted) cells.push_back(c);
  }

  // 2. Union of every cell with its occupied neighbours (half of the 8 suffice).
  std::vector<std::int32_t> parent(cells.size());
  std::iota(parent.begin(), parent.end(), 0);
  const int dx[4] = {-1, 0, 1, -1};
  const int dy[4] = {-1, -1, -1, 0};
  for (std::size_t i = 0; i < cells.size(); ++i) {
    for (int n = 0; n < 4; ++n) {
      const std::int32_t j = index.find(detail::voxel_key({cells[i].x + dx[n], cells[i].y + dy[n], cells[i].z}));
      if (j < 0) continue;
      const std::int32_t a = find_root(parent, static_cast<std::int32_t>(i));
      const std::int32_t b = find_root(parent, j);
      if (a != b) parent[static_cast<std::size_t>(std::max(a, b))] = std::min(a, b);
    }
  }

  // 3. Points grouped by the root of their cell.
  std::vector<std::int32_t> cluster_of_root(cells.size(), -1);
  for (std::size_t k = 0; k < subset.size(); ++k) {
    if (cell_of[k] < 0) continue;
    const auto root = static_cast<std::size_t>(find_root(parent, cell_of[k]));
    if (cluster_of_root[root] < 0) {
      cluster_of_root[root] = static_cast<std::int32_t>(clusters.size());
      clusters.emplace_back();
    }
    clusters[static_cast<std::size_t>(cluster_of_root[root])].push_back(subset[k]);
  }
  clusters.erase(std::remove_if(clusters.begin(), clusters.end(), [&](const auto& c) { return c.size() < min_size; }),
                 clusters.end());
  std::stable_sort(clusters.begin(), clusters.end(), [](const auto& a, const auto& b) { return a.size() > b.size(); });
  return clusters;
}

}  // namespace superion::recognition
