#include "slice_candidates.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>

#include "superion/recognition/clustering.h"

namespace superion::recognition::detail {

namespace {

double high_percentile(std::vector<float> values, double q) {
  if (values.empty()) return 0.0;
  auto k = static_cast<std::ptrdiff_t>(q * static_cast<double>(values.size() - 1));
  std::nth_element(values.begin(), values.begin() + k, values.end());
  return values[static_cast<std::size_t>(k)];
}

// Adds the candidate standing on these points, or merges it into one at the same place.
void add_candidate(std::vector<Candidate>& candidates, const Points3f& objects, const std::vector<float>& heights,
                   const std::vector<int>& members, const Vertical& vertical, double merge_distance) {
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  std::vector<float> h;
  h.reserve(members.size());
  for (const int i : members) {
    sum += objects[static_cast<std::size_t>(i)].cast<double>();
    h.push_back(heights[static_cast<std::size_t>(i)]);
  }
  const Eigen::Vector3d centroid = sum / static_cast<double>(members.size());
  const double top = high_percentile(std::move(h), 0.98);
  auto same = std::find_if(candidates.begin(), candidates.end(), [&](const Candidate& c) {
    return vertical.horizontal(c.position - centroid).norm() < merge_distance;
  });
  if (same == candidates.end()) {
    candidates.push_back({centroid, top, members.size()});
    return;
  }
  const double w = static_cast<double>(members.size()) / static_cast<double>(same->support + members.size());
  same->position = (1.0 - w) * same->position + w * centroid;
  same->top_height = std::max(same->top_height, top);
  same->support += members.size();
}

}  // namespace

std::vector<Candidate> slice_candidates(const Points3f& objects, const std::vector<float>& heights,
                                        const std::vector<HeightSlice>& slices, const DetectionConfig& config,
                                        double diameter, const Vertical& vertical) {
  std::vector<Candidate> candidates;
  const Eigen::Vector3d e1 = vertical.up.unitOrthogonal();
  const Eigen::Vector3d e2 = vertical.up.cross(e1);
  const double max_extent = config.max_cluster_extent_factor * diameter;
  const double merge_distance = config.candidate_merge_factor * diameter;
  const double cell = config.candidate_cell_factor * diameter;
  for (const auto& slice : slices) {
    const auto clusters = horizontal_clusters(objects, slice.indices, vertical.up,
                                              static_cast<float>(config.cluster_tolerance_m), config.min_cluster_points);
    for (const auto& cluster : clusters) {
      Eigen::Vector2d lo = Eigen::Vector2d::Constant(std::numeric_limits<double>::max());
      Eigen::Vector2d hi = -lo;
      for (const int i : cluster) {
        const Eigen::Vector3d p = objects[static_cast<std::size_t>(i)].cast<double>();
        lo = lo.cwiseMin(Eigen::Vector2d(p.dot(e1), p.dot(e2)));
        hi = hi.cwiseMax(Eigen::Vector2d(p.dot(e1), p.dot(e2)));
      }
      const double extent = (hi - lo).norm();
      if (extent > max_extent) continue;
      add_candidate(candidates, objects, heights, cluster, vertical, merge_distance);
      if (!(cell > 0.0) || extent <= cell) continue;
      std::map<std::pair<long, long>, std::vector<int>> cells;
      for (const int i : cluster) {
        const Eigen::Vector3d p = objects[static_cast<std::size_t>(i)].cast<double>();
        cells[{static_cast<long>(std::floor((p.dot(e1) - lo.x()) / cell)),
               static_cast<long>(std::floor((p.dot(e2) - lo.y()) / cell))}]
            .push_back(i);
      }
      for (const auto& [key, members] : cells) {
        if (members.size() >= config.min_cluster_points) {
          add_candidate(candidates, objects, heights, members, vertical, merge_distance);
        }
      }
    }
  }
  std::stable_sort(candidates.begin(), candidates.end(),
                   [](const Candidate& a, const Candidate& b) { return a.support > b.support; });
  if (candidates.size() > config.max_candidates) candidates.resize(config.max_candidates);
  return candidates;
}

}  // namespace superion::recognition::detail
