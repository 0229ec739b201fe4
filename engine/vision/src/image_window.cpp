#include "image_window.h"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>

namespace superion::vision::detail {

ImageWindow sample_window(const cv::Mat& frame, const cv::Point2d& centre, const cv::Size2d& size,
                          const cv::Size& out_size) {
  CV_Assert(!frame.empty() && out_size.width > 0 && out_size.height > 0);
  const int width = std::max(1, int(std::lround(size.width)));
  const int height = std::max(1, int(std::lround(size.height)));
  // Pixel x covers [x - 0.5, x + 0.5]: a window of w whole pixels starting at x0 is centred at
  // x0 + (w - 1) / 2.
  const int x0 = int(std::lround(centre.x - 0.5 * (width - 1)));
  const int y0 = int(std::lround(centre.y - 0.5 * (height - 1)));
  const cv::Rect wanted{x0, y0, width, height};
  const cv::Rect inside = wanted & cv::Rect{0, 0, frame.cols, frame.rows};

  cv::Mat crop;
  if (inside == wanted) {
    crop = frame(wanted);
  } else if (inside.area() > 0) {
    cv::copyMakeBorder(frame(inside), crop, inside.y - y0, (y0 + height) - (inside.y + inside.height), inside.x - x0,
                       (x0 + width) - (inside.x + inside.width), cv::BORDER_REPLICATE);
  } else {  // wholly outside: the nearest frame pixel, replicated
    const cv::Point nearest{std::clamp(x0, 0, frame.cols - 1), std::clamp(y0, 0, frame.rows - 1)};
    cv::resize(frame(cv::Rect{nearest, cv::Size{1, 1}}), crop, cv::Size{width, height}, 0, 0, cv::INTER_NEAREST);
  }
  ImageWindow out;
  out.centre = {x0 + 0.5 * (width - 1), y0 + 0.5 * (height - 1)};
  out.size = {double(width), double(height)};
  if (crop.size() == out_size) {
    out.pixels = crop.clone();
  } else {
    // Area averaging only when shrinking by 2 or more (its general, non-integer path is several
    // times slower than bilinear, and below 2x bilinear's aliasing is small).
    const bool shrinking = 2 * out_size.width <= width && 2 * out_size.height <= height;
    cv::resize(crop, out.pixels, out_size, 0, 0, shrinking ? cv::INTER_AREA : cv::INTER_LINEAR);
  }
  return out;
}

}  // namespace superion::vision::detail
