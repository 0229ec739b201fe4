#pragma once
// Resampling a window of the frame to a fixed size: the patches of KCF, of its scale filter and of
// Struck. Internal to the library.
#include <opencv2/core.hpp>

namespace superion::vision::detail {

struct ImageWindow {
  cv::Mat pixels;      // out_size, the frame's type
  cv::Point2d centre;  // frame px: the centre of the window actually sampled (whole-pixel aligned)
  cv::Size2d size;     // frame px: the window actually sampled
};

// The window of `size` (frame px, rounded to whole pixels) centred at `centre`, resampled to
// `out_size` (area averaging when shrinking by 2 or more, else bilinear); outside the frame the
// border pixels are replicated. Returns the centre and size of the whole-pixel window used, so that
// a displacement measured in the patch maps back to the frame without the rounding.
ImageWindow sample_window(const cv::Mat& frame, const cv::Point2d& centre, const cv::Size2d& size,
                          const cv::Size& out_size);

}  // namespace superion::vision::detail
