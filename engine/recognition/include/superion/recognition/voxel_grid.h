#pragma once
// Voxel-grid downsampling: every occupied cube of side voxel_size_m becomes the centroid of its
// points. Linear time (an open-addressing hash of voxel keys), deterministic output order.

#include <cstdint>
#include <vector>

#include "superion/recognition/types.h"

namespace superion::recognition {

// Points more than ~1e6 voxels from the origin cannot be keyed and are dropped (at 1 cm that is
// 10 km: a range crop always comes first).
[[nodiscard]] Points3f voxel_downsample(const Points3f& points, float voxel_size_m);

// The same for the finite points of a cloud within [min_range_m, max_range_m] of its origin, in
// one pass over the cloud (no copy of it), leaving out the points whose `keep` entry is 0 when a
// mask is given; counts the finite and the in-range points.
struct CloudCounts {
  std::size_t finite = 0;
  std::size_t in_range = 0;
};
[[nodiscard]] Points3f voxel_downsample(const InputCloud& cloud, float voxel_size_m, float min_range_m,
                                        float max_range_m, CloudCounts* counts = nullptr,
                                        const std::vector<std::uint8_t>* keep = nullptr);

}  // namespace superion::recognition
