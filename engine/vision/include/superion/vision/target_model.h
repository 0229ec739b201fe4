#pragma once
// The target model made from the operator's ROI: SIFT keypoints and descriptors of the ROI, its
// global PHOG, its corners, and how well it can be detected.
#include <opencv2/core.hpp>

#include <string_view>
#include <vector>

#include "superion/common/result.h"
#include "superion/vision/phog.h"
#include "superion/vision/quad.h"
#include "superion/vision/sift_features.h"

namespace superion::vision {

struct TargetModelConfig {
  double scale = 0.4;          // SIFT working scale of the model; use the detector's, (0, 4]
  SiftConfig sift{};           // no feature cap: the model is built once
  // Fewer SIFT keypoints: the ROI is textureless. A model with fewer keypoints than the detector's
  // min_inliers could never be found, so DAT requires min_keypoints >= detector.min_inliers.
  int min_keypoints = 25;      // [2, 100000]
  int min_roi_side_px = 8;     // smaller ROI (after clipping to the frame) is refused, [4, 4096]
  PhogConfig phog{};

  // Throws std::invalid_argument naming the bad key ("<prefix>.min_keypoints", ...).
  void validate(std::string_view prefix = "model") const;
};

struct ModelQuality {
  int keypoints = 0;
  bool textured = false;  // keypoints >= min_keypoints: the detector can find this target
};

struct TargetModel {
  cv::Rect2d roi;                       // in the model frame, pixels, clipped to it
  Quad corners{};                       // TL, TR, BR, BL of roi
  cv::Size image_size;                  // of the model frame
  std::vector<cv::KeyPoint> keypoints;  // model-frame pixels, all inside roi
  cv::Mat descriptors;                  // CV_32F, one row of 128 per keypoint
  Phog phog;                            // of roi
  // PHOG of roi with 0, 1, ..., phog.levels pyramid levels (the last is `phog`): the loss check
  // of a small box compares only the levels whose cells are large enough (TargetTrackerConfig).
  std::vector<Phog> phog_by_levels;
  ModelQuality quality;
};

// Builds the model from `frame` (any supported format) and `roi` (clipped to the frame). An error
// when the frame is unusable or the ROI lies outside it or is smaller than min_roi_side_px; a
// textureless ROI gives a model with quality.textured == false (tracking only, no re-detection).
Result<TargetModel> build_target_model(const cv::Mat& frame, const cv::Rect2d& roi, const TargetModelConfig& config);

}  // namespace superion::vision
