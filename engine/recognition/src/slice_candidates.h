#pragma once
// Candidates for the detection (paper, section 3, height slices): every slice of the cloud is
// split into Euclidean clusters; a cluster no wider than the target is a place where the target
// may stand, and clusters at the same place in different slices merge into one candidate.
// Internal to the library (src/).

#include <vector>

#include "superion/recognition/height_slices.h"
#include "superion/recognition/recognizer_config.h"

namespace superion::recognition::detail {

// Heights along the vertical: h(p) = up . p + offset (offset = the plane's when it is known, so
// that h is the height above the seabed).
struct Vertical {
  Eigen::Vector3d up = Eigen::Vector3d::UnitZ();
  double offset = 0.0;
  [[nodiscard]] double height(const Eigen::Vector3d& p) const { return up.dot(p) + offset; }
  [[nodiscard]] Eigen::Vector3d horizontal(const Eigen::Vector3d& p) const { return p - up * up.dot(p); }
};

struct Candidate {
  Eigen::Vector3d position = Eigen::Vector3d::Zero();  // centroid of its clusters
  double top_height = 0.0;                             // highest cluster top (98th percentile)
  std::size_t support = 0;                             // points in its clusters
};

// Candidates among points[...] (heights: theirs), most supported first, at most max_candidates.
// A cluster wider than max_cluster_extent_factor x diameter (the floor, several objects) is left
// out; with candidate_cell_factor > 0 one wider than a cell is also cut into horizontal cells of
// that size (x diameter), each a candidate of its own: touching objects of a pile.
[[nodiscard]] std::vector<Candidate> slice_candidates(const Points3f& points, const std::vector<float>& heights,
                                                      const std::vector<HeightSlice>& slices,
                                                      const DetectionConfig& config, double diameter,
                                                      const Vertical& vertical);

}  // namespace superion::recognition::detail
