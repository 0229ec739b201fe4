#pragma once
// A background-aware correlation filter (Kiani Galoogahi, Fagg, Lucey, "Learning Background-Aware
// Correlation Filters for Visual Tracking", ICCV 2017): a multi-channel linear correlation filter
// whose spatial support is only the target's box inside the larger window it is learnt on. Every
// cyclic shift of the whole window is a training sample, so the filter is learnt against the real
// background around the target, while what it correlates is only the target's part of the window:
// a static background cannot pull the response towards zero shift. Learnt by ADMM in the Fourier
// domain. Internal to our KCF.
#include <opencv2/core.hpp>

#include <vector>

#include "superion/vision/kcf.h"

namespace superion::vision::detail {

class BackgroundAwareFilter {
 public:
  explicit BackgroundAwareFilter(const BackgroundAwareConfig& config = {}) : config_(config) {}

  // `labels`: the desired response (CV_32F, the window's size in cells, peak at shift 0, as
  // gaussian_labels makes it); `support`: the filter's box in the window (cells). Forgets the model.
  void init(const cv::Mat& labels, const cv::Rect& support);

  // The full complex spectra (CV_32FC2) of `planes` (CV_32F, the window's size) times `window`,
  // into `spectra` (its buffers are reused).
  static void transform(const std::vector<cv::Mat>& planes, const cv::Mat& window, std::vector<cv::Mat>& spectra);

  // Interpolates the model's spectra towards `spectra` by `rate` (the first call after init takes
  // them as they are) and learns the filter from the model.
  void learn(const std::vector<cv::Mat>& spectra, double rate);

  // The correlation response (CV_32F, the window's size; element (r, c) is the cyclic shift
  // (c, r), as for the kernelized filter) of the learnt filter with the window of `spectra`.
  [[nodiscard]] cv::Mat response(const std::vector<cv::Mat>& spectra) const;

  [[nodiscard]] bool empty() const { return g_.empty(); }
  // The filter in the spatial domain (CV_32F per channel, the window's size): for the tests.
  [[nodiscard]] std::vector<cv::Mat> spatial_filter() const;

 private:
  void solve();

  BackgroundAwareConfig config_;
  cv::Mat labels_spectrum_;  // CV_32FC2
  cv::Rect support_;
  // Per channel, CV_32FC2: the model's spectra, and ADMM's g (the filter), h (g cut to the
  // support) and zeta (the Lagrange multipliers), in the Fourier domain.
  std::vector<cv::Mat> model_, g_, h_, zeta_;
  cv::Mat sum_, spatial_, cut_;            // reused buffers
  std::vector<float> norms_, products_;
};

}  // namespace superion::vision::detail
