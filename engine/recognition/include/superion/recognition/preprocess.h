#pragma once
// Pre-processing of a sensor cloud (paper, section 3): drop NaN points, keep the range
// [min_range_m, max_range_m], remove statistical outliers, downsample on a voxel grid.
// Statistical outlier removal (Rusu et al. 2008) drops a point whose mean distance to its
// neighbours exceeds mean + multiplier * stddev over the cloud. On an organised cloud the
// neighbours are its 8 pixel neighbours and the distance is divided by the range (the pixel grid
// spreads with range), which costs a few milliseconds and also removes the mixed pixels along
// depth edges; on an unorganised cloud they are the k nearest voxels after the voxel grid (a k-NN
// search on raw points would cost ten times more).

#include <cstddef>
#include <cstdint>
#include <vector>

#include "superion/common/result.h"
#include "superion/recognition/types.h"

namespace superion::recognition {

struct PreprocessConfig {
  double min_range_m = 0.2;
  double max_range_m = 6.0;
  double voxel_size_m = 0.01;
  int outlier_neighbours = 8;               // k of the statistical filter (unorganised); 0 disables it
  double outlier_stddev_multiplier = 1.0;   // drop mean k-NN distance > mean + m * stddev
  std::size_t max_voxels = 300000;          // beyond this the voxel grid coarsens (bounded time)
  std::size_t min_points = 30;              // fewer after filtering: an error, not a detection

  void validate() const;  // throws std::invalid_argument naming the key "preprocess.<name>"
};

struct PreprocessStats {
  std::size_t input_points = 0;
  std::size_t finite_points = 0;
  std::size_t in_range_points = 0;
  std::size_t voxel_points = 0;
  std::size_t output_points = 0;
  double voxel_size_used_m = 0.0;
};

// The filtered points, in the cloud's own (sensor) frame.
[[nodiscard]] Result<Points3f> preprocess(const InputCloud& cloud, const PreprocessConfig& config,
                                          PreprocessStats* stats = nullptr);

// Finite points within radius_m of centre_m: the tracking crop around the predicted pose.
[[nodiscard]] Points3f finite_points_in_sphere(const InputCloud& cloud, const Eigen::Vector3f& centre_m,
                                               float radius_m);

// Statistical outlier removal on a point set: a point goes when the mean distance to its k
// nearest neighbours exceeds mean + multiplier * stddev over the whole set.
[[nodiscard]] Points3f remove_statistical_outliers(const Points3f& points, int neighbours, double stddev_multiplier);

// The same test on an organised cloud's pixel grid (8 neighbours, distance over range): 1 for a
// pixel kept, 0 for an outlier or a point without a finite neighbour, 0 for NaN. All zeros when
// the cloud is not organised.
[[nodiscard]] std::vector<std::uint8_t> image_outlier_mask(const InputCloud& cloud, double stddev_multiplier);

}  // namespace superion::recognition
