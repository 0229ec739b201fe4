#pragma once
// DSST's scale filter (Danelljan et al., BMVC 2014, sec. 3): a one-dimensional correlation filter
// over S scale samples of the target, each a fHOG vector of the target resampled to a fixed model
// size. Internal to our KCF.
#include <opencv2/core.hpp>

#include <algorithm>
#include <vector>

#include "superion/vision/kcf.h"

namespace superion::vision::detail {

class ScaleFilter {
 public:
  // use_color: with a BGR frame, the Lab of each cell's mean colour beside fHOG (else fHOG only).
  explicit ScaleFilter(const ScaleFilterConfig& config, bool use_color = true)
      : config_(config), use_color_(use_color) {}

  // `frame` is 8-bit grey or BGR (the samples are made grey).
  // Learns the first model at `centre` with the box `target_size` (frame px) of scale 1.
  void init(const cv::Mat& frame, const cv::Point2d& centre, const cv::Size2d& target_size);
  // The scale (relative to init's box) that best explains the target at `centre`, given `scale`,
  // the current one; clamped to the allowed range.
  [[nodiscard]] double estimate(const cv::Mat& frame, const cv::Point2d& centre, double scale);
  // Interpolates the model towards the sample at `centre` and `scale` (on the frame of the last
  // estimate at the same centre and scale, or within half a step of it with refine_peak, its sample
  // is reused).
  void learn(const cv::Mat& frame, const cv::Point2d& centre, double scale);
  // `scale` within the range estimate() keeps to (set by init).
  [[nodiscard]] double clamp(double scale) const { return std::clamp(scale, min_scale_, max_scale_); }

 private:
  // The S scale samples' features, one column each (d x S, CV_32F), weighted by a Hann window over
  // the scales, transformed row by row (DFT over the scale axis): d x K complex, the K = (S + 1) / 2
  // non-negative frequencies.
  // The result is a view of spectra_, valid until the next call.
  const cv::Mat& sample_spectra(const cv::Mat& frame, const cv::Point2d& centre, double scale);
  // The window around `centre` at `scale` that every column is resampled from (big_*).
  void prepare_window(const cv::Mat& frame, const cv::Point2d& centre, double scale);
  // The unweighted features of the sample at factors_[i] (of the prepared window) into raw_'s column i.
  void sample_column(int i);

  ScaleFilterConfig config_;
  bool use_color_ = true;
  cv::Size2d base_size_;     // init's box, frame px
  cv::Size model_size_;      // px every scale sample is resampled to
  cv::Mat factors_;          // 1 x S, the sampled scales (S = config.sampled_scales)
  cv::Mat interpolated_factors_, interpolated_positions_;  // 1 x S_i: a^m, and where each lies in samples
  cv::Mat dft_matrix_;       // S x 2K: the Hann window and the DFT over the scales, K = (S + 1) / 2
  // The spectra below keep the K non-negative frequencies (the samples are real).
  cv::Mat labels_spectrum_;  // 1 x K complex, DFT of the Gaussian label centred on the middle scale
  cv::Mat shifted_labels_;   // 1 x K complex, the label of a reused sample (learn())
  cv::Mat numerator_;        // d x K complex, A = conj(G) . F (eq. 5a)
  cv::Mat denominator_;      // 1 x K complex, B = sum_l conj(F^l) . F^l (eq. 5b)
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
  std::vector<cv::Mat> planes_;
  // The last estimate's sample: learn() at the same centre and scale (the scale did not change)
  // reuses it instead of sampling the same window again.
  cv::Mat last_sample_;
  cv::Point2d last_centre_;
  double last_scale_ = 0.0;
};

}  // namespace superion::vision::detail
