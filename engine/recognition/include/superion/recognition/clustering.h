#pragma once
// Clusters of a height slice: the connected components of its occupied cells on a horizontal
// grid (cells of cell_m, 8-connected), found by union-find over a hash of the cells. A slice is
// thin, so this is Euclidean clustering (Rusu 2009, section 4.2) in the plane, in linear time:
// a kd-tree search per point cost ten times more on slices that cut through the floor.

#include <cstddef>
#include <vector>

#include "superion/recognition/types.h"

namespace superion::recognition {

// Clusters of points[subset[...]] with at least min_size members, as indices into points,
// largest first. Cells lie across `up` (the vertical; need not be unit length).
[[nodiscard]] std::vector<std::vector<int>> horizontal_clusters(const Points3f& points, const std::vector<int>& subset,
                                                                const Eigen::Vector3d& up, float cell_m,
                                                                std::size_t min_size);

}  // namespace superion::recognition
