#pragma once
// PHOG, the pyramid histogram of oriented gradients (Bosch, Zisserman, Munoz, "Representing shape
// with a spatial pyramid kernel", CIVR 2007): orientation histograms of the gradients at Canny edge
// pixels, over the cells of a spatial pyramid, concatenated and normalised. DAT compares the PHOG
// of the tracked box with the model's to decide that the track is lost.
#include <opencv2/core.hpp>

#include <cstddef>
#include <string_view>
#include <vector>

#include "superion/common/result.h"

namespace superion::vision {

// Defaults (docs/vision.md): 12 bins and Canny 20/60 separate the true target from a box shifted
// by half its width better than the reference's 60 bins and 50/150 on the development sequences;
// with 60 bins the histograms of a small ROI are so sparse that the same target in two frames is
// already at chi-square ~1.
struct PhogConfig {
  int bins = 12;                    // orientation bins, [1, 360]
  double angle_range_deg = 360.0;   // 360 (signed gradient) or 180 (unsigned)
  int levels = 2;                   // pyramid levels 0..levels, level l has 4^l cells; [0, 4]
  double canny_low = 20.0;          // Canny hysteresis thresholds on 8-bit grey, (0, 1000]
  double canny_high = 60.0;         // >= canny_low
  // A patch whose grey-level standard deviation sigma is below this has both thresholds scaled by
  // max(min_threshold_scale, sigma / contrast_reference), so that a darker or hazier view of the
  // same target gives the same edges (with fixed thresholds a view at half contrast loses its
  // weaker edges, and its PHOG moves away from the model's). [0, 128]; 0: fixed thresholds.
  double contrast_reference = 32.0;
  double min_threshold_scale = 0.25;  // (0, 1]: a nearly flat patch does not turn its noise into edges
  int max_side_px = 128;            // larger ROIs are shrunk to this longer side first; 0 = never

  // Throws std::invalid_argument naming the bad key ("<prefix>.bins", ...).
  void validate(std::string_view prefix = "phog") const;
};

struct Phog {
  std::vector<float> histogram;  // bins x (1 + 4 + ... + 4^levels) values, summing to 1 (or all 0)
  int edge_pixels = 0;           // Canny edge pixels that voted; 0 means a featureless patch
};

// Length of the descriptor: bins * (4^(levels+1) - 1) / 3.
std::size_t phog_length(const PhogConfig& config);

// Orientation bin of a gradient direction angle_deg in [0, angle_range_deg]: floor(angle * bins /
// range). An angle of exactly the range (360, or 180 unsigned) is the direction of 0 degrees and
// wraps to bin 0 instead of indexing one past the end.
int orientation_bin(double angle_deg, const PhogConfig& config);

// PHOG of an 8-bit grey patch (the whole patch is the ROI).
Result<Phog> compute_phog(const cv::Mat& gray_patch, const PhogConfig& config);

// PHOG of the ROI of a frame of any supported format (see frame.h); the ROI is clipped to the
// frame and must keep at least 4x4 pixels.
Result<Phog> compute_phog(const cv::Mat& frame, const cv::Rect2d& roi, const PhogConfig& config);

// Chi-square distance sum_i (a_i - b_i)^2 / (a_i + b_i) over bins with a_i + b_i > 0; in [0, 2] for
// two histograms that sum to 1. Histograms of different length have distance +infinity.
double chi_square_distance(const std::vector<float>& a, const std::vector<float>& b);

}  // namespace superion::vision
