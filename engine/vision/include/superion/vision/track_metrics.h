#pragma once
// The OTB scores (Wu, Lim, Yang, "Online Object Tracking: A Benchmark", CVPR 2013): overlap
// success curve and its area, centre-error precision.
#include <opencv2/core.hpp>

#include <vector>

namespace superion::vision {

// Intersection over union of two boxes; 0 when either is empty or they do not overlap.
double iou(const cv::Rect2d& a, const cv::Rect2d& b);

// Distance between the box centres, pixels.
double center_error_px(const cv::Rect2d& a, const cv::Rect2d& b);

// Mean over the overlap thresholds 0, 0.05, ..., 1 of the fraction of frames with IoU above the
// threshold (a frame without a box counts as IoU 0). 0 for no frames.
double success_auc(const std::vector<double>& ious);

// Fraction of frames whose centre error is at most threshold_px (a frame without a box has an
// infinite error). 0 for no frames.
double precision_at(const std::vector<double>& center_errors_px, double threshold_px);

// The OTB success curve: for each overlap threshold 0, 0.05, ..., 1 (kSuccessThresholds values)
// the fraction of frames with IoU above it. success_auc() is its mean. All zero for no frames.
inline constexpr int kSuccessThresholds = 21;
std::vector<double> success_curve(const std::vector<double>& ious);

// The OTB precision curve: for each centre-error threshold 0, 1, ..., max_px pixels the fraction of
// frames within it (element d is precision_at(errors, d)). All zero for no frames.
inline constexpr int kPrecisionMaxPx = 50;
std::vector<double> precision_curve(const std::vector<double>& center_errors_px, int max_px = kPrecisionMaxPx);

}  // namespace superion::vision
