#include "colour_search.h"

#include <opencv2/imgproc.hpp>

#include "superion/vision/frame.h"

#include <algorithm>
#include <cmath>

namespace superion::vision::detail {
namespace {

double scale_for(const cv::Size2d& size) {
  const double side = 0.5 * (size.width + size.height);
  return side > ColourSearch::kSearchSidePx ? ColourSearch::kSearchSidePx / side : 1.0;
}

// Any accepted frame (frame.h) as 8-bit BGR, a grey one replicated as our KCF's colour model takes
// it; false for a frame that is not one.
bool as_bgr(const cv::Mat& frame, cv::Mat& out) {
  Result<cv::Mat> bgr = to_bgr8(frame);
  if (!bgr) return false;
  out = std::move(bgr).value();
  return true;
}

}  // namespace

bool ColourSearch::shrunk(const cv::Mat& frame, double scale, cv::Mat& out) {
  cv::Mat bgr;
  if (!as_bgr(frame, bgr)) return false;
  if (scale < 1.0) {
    const cv::Size to{std::max(1, int(std::lround(bgr.cols * scale))), std::max(1, int(std::lround(bgr.rows * scale)))};
    cv::resize(bgr, out, to, 0, 0, cv::INTER_AREA);
  } else {
    out = bgr;
  }
  return true;
}

bool ColourSearch::integral_at(const cv::Mat& frame, double scale) const {
  if (!shrunk(frame, scale, small_)) return false;
  histogram_.likelihood(small_, likelihood_);
  cv::integral(likelihood_, integral_, CV_64F);
  return true;
}

double ColourSearch::contrast_at(int x, int y, int w, int h) const {
  const int cols = integral_.cols - 1, rows = integral_.rows - 1;
  const auto sum = [&](int x0, int y0, int x1, int y1, double& count) {
    x0 = std::clamp(x0, 0, cols), x1 = std::clamp(x1, 0, cols), y0 = std::clamp(y0, 0, rows), y1 = std::clamp(y1, 0, rows);
    count = double(x1 - x0) * double(y1 - y0);
    return integral_.at<double>(y1, x1) - integral_.at<double>(y0, x1) - integral_.at<double>(y1, x0) +
           integral_.at<double>(y0, x0);
  };
  // The ring: the box grown by half its mean side on each axis in total (as the colour scale
  // rescue's), less the box, clipped to the map.
  const int grow = std::max(1, int(std::lround(0.25 * (w + h))));
  double inner_count = 0.0, outer_count = 0.0;
  const double inner = sum(x, y, x + w, y + h, inner_count);
  const double outer = sum(x - grow, y - grow, x + w + grow, y + h + grow, outer_count);
  if (inner_count < 1.0 || outer_count - inner_count < 1.0) return inner_count < 1.0 ? -1.0 : inner / inner_count;
  return inner / inner_count - (outer - inner) / (outer_count - inner_count);
}

bool ColourSearch::learn(const cv::Mat& frame, const cv::Rect2d& roi) {
  const double scale = scale_for(roi.size());
  cv::Mat small;
  if (!shrunk(frame, scale, small)) return false;
  const cv::Rect2d target{roi.x * scale, roi.y * scale, roi.width * scale, roi.height * scale};
  const cv::Rect inside = cv::Rect(cv::Point(int(std::lround(target.x)), int(std::lround(target.y))),
                                   cv::Size(std::max(1, int(std::lround(target.width))),
                                            std::max(1, int(std::lround(target.height))))) &
                          cv::Rect(0, 0, small.cols, small.rows);
  if (inside.area() <= 0 || inside.area() >= small.cols * small.rows) return false;
  // No inner padding: the whole box is the target's; the background, the whole rest of the frame.
  histogram_.clear();
  const double whole_frame = 2.0 * double(small.cols + small.rows) / std::max(1.0, 0.5 * (target.width + target.height));
  histogram_.learn(small, target, 1.0, 0.0, whole_frame);
  histogram_.likelihood(small, likelihood_);
  cv::integral(likelihood_, integral_, CV_64F);
  reference_contrast_ = contrast_at(inside.x, inside.y, inside.width, inside.height);
  return true;
}

std::optional<ColourSearch::Candidate> ColourSearch::find(const cv::Mat& frame, const cv::Size2d& size) const {
  if (empty() || frame.empty() || !(size.width > 0.0 && size.height > 0.0)) return std::nullopt;
  const double scale = scale_for(size);
  if (!integral_at(frame, scale)) return std::nullopt;
  const int cols = integral_.cols - 1, rows = integral_.rows - 1;
  const int w = std::max(1, int(std::lround(size.width * scale))), h = std::max(1, int(std::lround(size.height * scale)));
  if (w > cols || h > rows) return std::nullopt;
  Candidate best;
  best.contrast = -2.0;
  cv::Point at;
  for (int y = 0; y + h <= rows; ++y) {
    for (int x = 0; x + w <= cols; ++x) {
      const double c = contrast_at(x, y, w, h);
      if (c > best.contrast) {
        best.contrast = c;
        at = {x, y};
      }
    }
  }
  // Back to frame px, the box's centre kept and its size the one asked for.
  const cv::Point2d centre{(at.x + 0.5 * w) / scale, (at.y + 0.5 * h) / scale};
  best.box = cv::Rect2d{centre.x - 0.5 * size.width, centre.y - 0.5 * size.height, size.width, size.height} &
             cv::Rect2d{0.0, 0.0, double(frame.cols), double(frame.rows)};
  return best;
}

}  // namespace superion::vision::detail
