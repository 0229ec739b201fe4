#pragma once
// A search of the whole frame for a target by its colours: the way back for a target the detector
// cannot find (a textureless model), whose tracker has lost it. The target's colours are learnt
// against those of the whole rest of the frame (ColorHistogram, the background being the frame),
// and the box of the target's size whose mean foreground likelihood most exceeds that of the ring
// around it is the candidate. Internal to TargetTracker, which verifies a candidate with PHOG.
#include <opencv2/core.hpp>

#include <optional>

#include "color_histogram.h"

namespace superion::vision::detail {

class ColourSearch {
 public:
  struct Candidate {
    cv::Rect2d box;         // frame px
    double contrast = 0.0;  // mean likelihood in the box minus that of its ring, [-1, 1]
  };

  // The target's colours from `roi` on `frame` (any frame frame.h accepts, as 8-bit BGR), the
  // rest of the frame as the background; also the contrast of the ROI itself
  // (reference_contrast()). False (nothing learnt) for a frame that is not one, or when the ROI
  // leaves no pixel for one of the two. find() gives nothing for such a frame.
  bool learn(const cv::Mat& frame, const cv::Rect2d& roi);
  [[nodiscard]] bool empty() const { return histogram_.empty(); }
  void clear() { histogram_.clear(); }
  [[nodiscard]] double reference_contrast() const { return reference_contrast_; }

  // The best box of `size` frame px over `frame`, wholly inside it; nothing when no such box fits
  // or no model was learnt. The frame is searched at a scale that brings the target's mean side
  // to about kSearchSidePx (never enlarged).
  [[nodiscard]] std::optional<Candidate> find(const cv::Mat& frame, const cv::Size2d& size) const;

  static constexpr int kBins = 16;              // per channel
  static constexpr double kSearchSidePx = 16.0;  // the target's mean side in the searched image

 private:
  // `frame` as 8-bit BGR resized by `scale` (< 1; else as it is); false for an unusable frame.
  static bool shrunk(const cv::Mat& frame, double scale, cv::Mat& out);
  // The likelihood map of `frame` at `scale`, as its integral image; false for an unusable frame.
  bool integral_at(const cv::Mat& frame, double scale) const;
  // Contrast of a w x h box at whole-pixel origin (x, y) of the map of integral_.
  [[nodiscard]] double contrast_at(int x, int y, int w, int h) const;

  ColorHistogram histogram_{kBins};
  double reference_contrast_ = 0.0;
  mutable cv::Mat small_, likelihood_, integral_;
};

}  // namespace superion::vision::detail
