#pragma once
// Staple's colour model (Bertinetto, Valmadre, Golodetz, Miksik, Torr, "Staple: Complementary
// Learners for Real-Time Tracking", CVPR 2016): foreground and background colour
// histograms, the per-pixel foreground likelihood they give, and the mean likelihood over a box of
// the target's size for every cyclic cell shift of a correlation filter's window (by integral
// image), so that it can be merged with the filter's response. Internal to our KCF.
#include <opencv2/core.hpp>

#include <vector>

namespace superion::vision::detail {

class ColorHistogram {
 public:
  // `bins` per channel: bins^3 joint bins for a BGR patch, bins for a grey one.
  explicit ColorHistogram(int bins) : bins_(bins) {}

  // Learns from `patch` (8-bit BGR or grey) with the target box `target` (patch px, edge
  // coordinates as a cv::Rect's: pixel i spans [i, i + 1)): the foreground histogram from the target
  // box shrunk by `inner_padding` x (w + h) / 2 on each axis (in total, centred), the background
  // from the box grown by `background_grow` x (w + h) / 2 on each axis (clipped to the patch; a
  // large factor: the whole patch) minus the target box. Each is normalised to
  // sum 1 (relative frequencies) and interpolated into the model with `rate` (the first call, or
  // a change of channels, takes it as it is).
  void learn(const cv::Mat& patch, const cv::Rect2d& target, double rate, double inner_padding = kInnerPadding,
             double background_grow = 1.0);

  // Per-pixel foreground likelihood P(O | colour) = fg / (fg + bg) of `patch` (CV_32F, 0 where the
  // colour was seen in neither region). Needs a learnt model of the patch's channel count.
  void likelihood(const cv::Mat& patch, cv::Mat& out) const;

  [[nodiscard]] bool empty() const { return foreground_.empty(); }
  void clear() {
    foreground_.clear();
    background_.clear();
  }

  // Staple's inner padding of the foreground region (fraction of the mean side).
  static constexpr double kInnerPadding = 0.2;

 private:
  [[nodiscard]] int bin_count(int channels) const { return channels == 3 ? bins_ * bins_ * bins_ : bins_; }
  // The joint bin of every pixel (CV_32S of the patch's size).
  void bin_indices(const cv::Mat& patch, cv::Mat& out) const;

  int bins_;
  int channels_ = 0;
  std::vector<float> foreground_, background_;
  std::vector<float> fg_counts_, bg_counts_;  // reused per learn
  mutable cv::Mat indices_;
};

// The mean of `map` (CV_32F) over a box of `box` px centred at `centre` (pixel-centre coordinates:
// pixel i's centre is i) + shift x `cell_px` for every
// cyclic shift of a `cells` response: element (r, c) is the shift (wrapped(c), wrapped(r)) cells,
// wrapped(i) = i for i <= n/2, else i - n (the layout of a correlation filter's response). The box
// is `box` rounded to whole pixels; the part outside the map counts 0, and the sum is divided by the
// whole box's area. Constant cost per shift. CV_32F of `cells`.
// The map is given by its integral image `integral` (cv::integral of the CV_32F map, CV_64F): the
// functions below share one per map.
cv::Mat box_mean_scores(const cv::Mat& integral, const cv::Point2d& centre, const cv::Size2d& box, int cell_px,
                        const cv::Size& cells);

// The factor f = step^k, |k| <= steps, for which a box of f x `size` px centred at `centre`
// (pixel-centre coordinates) has the largest mean of `map` (CV_32F) minus the mean over the ring
// around it: the box grown by (w + h) / 2 on each axis, less the box, both clipped to the map. A
// factor whose box or ring has no pixel in the map does not count; ties, and a map without
// contrast, keep 1. `integral` as for box_mean_scores.
double best_box_factor(const cv::Mat& integral, const cv::Point2d& centre, const cv::Size2d& size, int steps,
                       double step);

}  // namespace superion::vision::detail
