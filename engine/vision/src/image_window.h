#pragma once
// Resampling a window of the frame to a fixed size: the patches of KCF, of its scale filter and of
// Struck. Internal to the library.
#include <opencv2/core.hpp>

#include <vector>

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

// The same window turned by `angle` radians about `centre` (clockwise on screen: the output's x axis
// runs along (cos angle, sin angle) in the frame), i.e. the frame seen in the axes of a target
// turned by that angle. The upright window around it is sampled first (sample_window, so area
// averaging when shrinking), then turned by resample_affine. The window is exactly `size` about
// `centre`, which the result returns. angle 0 is sample_window itself.
ImageWindow sample_window(const cv::Mat& frame, const cv::Point2d& centre, const cv::Size2d& size,
                          const cv::Size& out_size, double angle);

// Bilinear resampling by an affine map: out(u, v) = src(M (u, v, 1)), pixel-centre coordinates, the
// border replicated, exact weights. 8-bit, 1 or 3 channels.
void resample_affine(const cv::Mat& src, const cv::Matx23d& out_to_src, const cv::Size& out_size, cv::Mat& out);

// Bilinear resampling by an axis-aligned affine map: out(u, v) = src(origin.x + step.x u,
// origin.y + step.y v), pixel-centre coordinates, the border replicated (cv::warpAffine with
// WARP_INVERSE_MAP, INTER_LINEAR, BORDER_REPLICATE for a diagonal map, but with exact weights where
// OpenCV quantises the position to 1/32 pixel). 8-bit, 1 or 3 channels. For the small samples of
// the scale filter, where warpAffine's set-up (a coordinate map per block, a parallel loop) costs
// several times the interpolation.
void resample_scaled(const cv::Mat& src, const cv::Point2d& origin, const cv::Point2d& step, const cv::Size& out_size,
                     cv::Mat& out);

// The mean of every cell x cell block of an 8-bit image whose sides are whole cells: what
// cv::resize with INTER_AREA gives for that whole factor (the same rounding, except for a factor
// of 2, where OpenCV's own fast path rounds halves up), without its set-up.
void cell_means(const cv::Mat& image8, int cell, cv::Mat& out);

// CIE L*a*b* (D65, sRGB gamma) of every pixel of an 8-bit BGR image, appended to `planes` as three
// CV_32F planes scaled as OpenCV's 8-bit Lab divided by 255, minus 0.5: L/100 - 0.5,
// (a + 128)/255 - 0.5, (b + 128)/255 - 0.5, each in about [-0.5, 0.5]. Our own conversion, meant for
// small images (the cell means of a patch): OpenCV's 8-bit BGR2Lab builds lookup tables on its first
// call, about 145 ms on this machine, which a tracker's first frame would pay.
void append_lab_planes(const cv::Mat& bgr8, std::vector<cv::Mat>& planes);

}  // namespace superion::vision::detail
