#pragma once
// DSST's scale filter (Danelljan et al., BMVC 2014, sec. 3): a one-dimensional correlation filter
// over S scale samples of the target, each a fHOG vector of the target resampled to a fixed model
// size. The same filter over S turns of the target instead (Axis::rotation) estimates its in-plane
// rotation. Internal to our KCF.
#include <opencv2/core.hpp>

#include <algorithm>
#include <cmath>
#include <vector>

#include "superion/vision/kcf.h"

namespace superion::vision::detail {

class ScaleFilter {
 public:
  // What the samples vary: the scale (factors a^n, DSST) or the in-plane angle (turns of n steps
  // of log(scale_step) radians, at the current scale; the angle kept within +-max_angle).
  enum class Axis { scale, rotation };
  // use_color: with a BGR frame, the Lab of each cell's mean colour beside fHOG (else fHOG only).
  // anchor_weight: the share of the response that comes from the first model (learnt at init and
  // never updated) beside the adaptive one, [0, 1]. It ties the estimate to the target as first
  // seen: a slow change is not learnt away into the adaptive model, and the estimate does not
  // wander on a target that deforms (docs/vision.md, "The rotation filter").
  explicit ScaleFilter(const ScaleFilterConfig& config, bool use_color = true, Axis axis = Axis::scale,
                       double max_angle = 0.0, double anchor_weight = 0.0)
      : config_(config), use_color_(use_color), axis_(axis), max_angle_(max_angle), anchor_weight_(anchor_weight) {}

  // `frame` is 8-bit grey or BGR (the samples are made grey). Every sample is taken in the axes of
  // the target turned by `angle` (radians, clockwise on screen).
  // Learns the first model at `centre` with the box `target_size` (frame px) of scale 1.
  void init(const cv::Mat& frame, const cv::Point2d& centre, const cv::Size2d& target_size, double angle = 0.0);
  // The value along the filter's axis that best explains the target at `centre`, given the current
  // `scale` (relative to init's box) and `angle`: the scale (Axis::scale) or the angle
  // (Axis::rotation), clamped to the allowed range.
  [[nodiscard]] double estimate(const cv::Mat& frame, const cv::Point2d& centre, double scale, double angle = 0.0);
  // Interpolates the model towards the sample at `centre`, `scale` and `angle` (on the frame of the
  // last estimate at the same centre, scale and angle, or within half a step of it along the axis
  // with refine_peak, its sample is reused).
  void learn(const cv::Mat& frame, const cv::Point2d& centre, double scale, double angle = 0.0);
  // A value along the axis within the range estimate() keeps to (set by init). A rotation over the
  // full range (max_angle 180 degrees) wraps to (-pi, pi] instead, so that a target turning over
  // (a motorbike looping, a vehicle turning on the spot) goes on being followed.
  [[nodiscard]] double clamp(double value) const {
    if (axis_ == Axis::rotation && max_scale_ >= CV_PI - 1e-9) return std::remainder(value, 2.0 * CV_PI);
    return std::clamp(value, min_scale_, max_scale_);
  }

 private:
  // The S scale samples' features, one column each (d x S, CV_32F), weighted by a Hann window over
  // the scales, transformed row by row (DFT over the scale axis): d x K complex, the K = (S + 1) / 2
  // non-negative frequencies.
  // The result is a view of spectra_, valid until the next call.
  const cv::Mat& sample_spectra(const cv::Mat& frame, const cv::Point2d& centre, double scale, double angle);
  // The window around `centre` at `scale` and `angle` that every column is resampled from (big_*).
  void prepare_window(const cv::Mat& frame, const cv::Point2d& centre, double scale, double angle);
  // The unweighted features of the sample at factors_[i] (of the prepared window) into raw_'s column i.
  void sample_column(int i);

  // The sample's position along the axis: a factor (scale) or an angle (rotation) of step^n.
  [[nodiscard]] double along(double factor) const { return axis_ == Axis::scale ? factor : std::log(factor); }

  ScaleFilterConfig config_;
  bool use_color_ = true;
  Axis axis_ = Axis::scale;
  double max_angle_ = 0.0;  // radians, Axis::rotation
  double anchor_weight_ = 0.0;
  cv::Size2d base_size_;     // init's box, frame px
  cv::Size model_size_;      // px every scale sample is resampled to
  cv::Mat factors_;          // 1 x S, the sampled scales (S = config.sampled_scales), step^n
  cv::Mat interpolated_factors_, interpolated_positions_;  // 1 x S_i: a^m, and where each lies in samples
  cv::Mat dft_matrix_;       // S x 2K: the Hann window and the DFT over the scales, K = (S + 1) / 2
  // The spectra below keep the K non-negative frequencies (the samples are real).
  cv::Mat labels_spectrum_;  // 1 x K complex, DFT of the Gaussian label centred on the middle scale
  cv::Mat shifted_labels_;   // 1 x K complex, the label of a reused sample (learn())
  cv::Mat numerator_;        // d x K complex, A = conj(G) . F (eq. 5a)
  cv::Mat denominator_;      // 1 x K complex, B = sum_l conj(F^l) . F^l (eq. 5b)
  cv::Mat first_numerator_, first_denominator_;  // A and B of init's sample (anchor_weight)
  double min_scale_ = 1.0, max_scale_ = 1.0;
  // Buffers reused from frame to frame: the d x S matrices exceed glibc's mmap threshold, and
  // allocating them per call costs page faults every frame.
  // raw_: d x S, the samples' features before the Hann window.
  cv::Mat raw_, spectra_, sample_, cell_colors_;
  // The prepared window (grey and the frame's own type), frame px per window px on each axis, the
  // window pixel of the requested centre, and the scale it was prepared for.
  cv::Mat big_gray_, big_bgr_;
  cv::Point2d big_ratio_, big_centre_;
  double window_scale_ = 1.0;
  double largest_turn_ = 0.0;  // radians, Axis::rotation: the furthest sample's turn
  std::vector<cv::Mat> planes_;
  // The last estimate's sample: learn() at the same centre and scale (the scale did not change)
  // reuses it instead of sampling the same window again.
  cv::Mat last_sample_;
  cv::Point2d last_centre_;
  double last_scale_ = 0.0, last_angle_ = 0.0;
};

}  // namespace superion::vision::detail
