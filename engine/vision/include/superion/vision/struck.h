#pragma once
// Struck: adaptive tracking-by-detection with a kernelised structured-output SVM (Hare, Golodetz,
// Saffari, Vineet, Cheng, Hicks, Torr, TPAMI 2016). The output space is the 2-D translation of
// the box; the SVM is learned online with LaRank and a support-vector budget, on Haar-like
// features with a Gaussian kernel. Fixed box size. The update's confidence is the SVM score
// F(x, y) of the chosen box.
#include <memory>
#include <string_view>

#include "superion/vision/tracker.h"

namespace superion::vision {

struct StruckConfig {  // defaults are the paper's (sec. 6.1), but for the working scale
  // The frame is resampled so that sqrt(target area) is at most this many pixels (never
  // enlarged); radii below are in these working pixels. Bounds the cost per frame. [8, 512]
  double working_target_px = 40.0;
  double search_radius_px = 30.0;    // dense grid of translations within this radius, [1, 200]
  int search_step_px = 1;            // grid step, [1, 10]
  int training_rings = 5;            // polar sampling for learning: rings ... [1, 20]
  int training_angles = 16;          // ... times angles, [4, 64]
  double training_radius_px = 60.0;  // radius of the outer ring (paper: 2 x search radius), [1, 400]
  double svm_c = 100.0;              // slack weight C, (0, 1e6]
  double kernel_sigma = 0.2;         // Gaussian kernel exp(-sigma |x - z|^2), (0, 100]
  int budget = 100;                  // support vectors kept, [2, 10000]
  int process_old_steps = 10;        // LaRank n_R per frame, [0, 100]
  int optimize_steps = 10;           // LaRank n_O per ProcessOld, [0, 100]

  void validate(std::string_view prefix = "struck") const;
};

std::unique_ptr<Tracker> make_struck_tracker(const StruckConfig& config = {});

}  // namespace superion::vision
