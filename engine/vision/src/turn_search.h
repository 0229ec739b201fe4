#pragma once
// The turn search of our KCF's rotation filter (RotationFilterConfig::search_step_deg): a check of
// the filter's angle against the target as first seen, over the whole turn. The rotation filter
// follows a turn from frame to frame within its range; a turn it fell behind (a roll faster than
// it caught at its start) leaves the angle wrong for good, since its adaptive model and the
// translation filter's learn the view in the wrong axes. Internal to our KCF.
#include <opencv2/core.hpp>

#include <optional>
#include <vector>

#include "superion/vision/kcf.h"

namespace superion::vision::detail {

class TurnSearch {
 public:
  explicit TurnSearch(const RotationFilterConfig& config) : config_(config) {}

  // Whether the search runs (search_step_deg > 0).
  [[nodiscard]] bool enabled() const { return config_.search_step_deg > 0.0; }

  // Learns the target's appearance: the box `size` (frame px) at `centre` (pixel-centre
  // coordinates) seen in the axes of the target turned by `angle` (radians, clockwise on screen).
  // `frame` 8-bit grey or BGR.
  void init(const cv::Mat& frame, const cv::Point2d& centre, const cv::Size2d& size, double angle);

  // The target's similarity to its first view at the current `angle` (the rotation filter's
  // estimate, with the box `size` at `centre`), against its running mean; when it has fallen below
  // search_gate x that mean, the similarity at every turn search_step_deg apart over the whole
  // circle. Returns the turned angle to take instead when one is better than the current by
  // search_margin and at least search_accept x the running mean; nullopt keeps the angle. The
  // running mean then takes the similarity of the angle kept.
  [[nodiscard]] std::optional<double> check(const cv::Mat& frame, const cv::Point2d& centre, const cv::Size2d& size,
                                            double angle);

  // Forgets the first view and the running mean (a tracker's reset; init learns them again).
  void clear() {
    anchor_.release();
    mean_ = 0.0;
    count_ = 0;
  }

 private:
  // The similarity of the view at `angle` to the first view: the correlation of their fHOG
  // vectors, in [-1, 1] (0 for a featureless view). After init.
  [[nodiscard]] double similarity(const cv::Mat& frame, const cv::Point2d& centre, const cv::Size2d& size,
                                  double angle);
  // The fHOG vector of the view (model_size_ px, 4 px cells), its mean removed, of unit norm (all
  // zero when flat).
  void describe(const cv::Mat& frame, const cv::Point2d& centre, const cv::Size2d& size, double angle, cv::Mat& out);

  RotationFilterConfig config_;
  cv::Size model_size_;
  cv::Mat anchor_;  // 1 x d, CV_32F: the first view's vector
  double mean_ = 0.0;
  int count_ = 0;
  cv::Mat gray_, view_;
  std::vector<cv::Mat> planes_;
};

}  // namespace superion::vision::detail
