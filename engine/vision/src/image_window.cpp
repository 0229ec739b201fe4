#include "image_window.h"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <array>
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

namespace {

// sRGB 8-bit value to linear light in [0, 1] (IEC 61966-2-1), for every value.
const std::array<float, 256>& srgb_to_linear() {
  static const std::array<float, 256> table = [] {
    std::array<float, 256> t{};
    for (int v = 0; v < 256; ++v) {
      const double c = v / 255.0;
      t[std::size_t(v)] = float(c <= 0.04045 ? c / 12.92 : std::pow((c + 0.055) / 1.055, 2.4));
    }
    return t;
  }();
  return table;
}

// CIE's f(t) of the L*a*b* definition.
float lab_f(float t) { return t > 0.008856f ? std::cbrt(t) : 7.787f * t + 16.0f / 116.0f; }

}  // namespace

void append_lab_planes(const cv::Mat& bgr8, std::vector<cv::Mat>& planes) {
  CV_Assert(bgr8.type() == CV_8UC3);
  const std::array<float, 256>& linear = srgb_to_linear();
  const std::size_t first = planes.size();
  planes.resize(first + 3);
  for (std::size_t c = first; c < first + 3; ++c) planes[c].create(bgr8.size(), CV_32F);
  for (int y = 0; y < bgr8.rows; ++y) {
    const cv::Vec3b* in = bgr8.ptr<cv::Vec3b>(y);
    float* l_row = planes[first].ptr<float>(y);
    float* a_row = planes[first + 1].ptr<float>(y);
    float* b_row = planes[first + 2].ptr<float>(y);
    for (int x = 0; x < bgr8.cols; ++x) {
      const float b = linear[in[x][0]], g = linear[in[x][1]], r = linear[in[x][2]];
      // sRGB primaries, D65 white (X and Z divided by the white point's).
      const float fx = lab_f((0.412453f * r + 0.357580f * g + 0.180423f * b) / 0.950456f);
      const float Y = 0.212671f * r + 0.715160f * g + 0.072169f * b;
      const float fy = lab_f(Y);
      const float fz = lab_f((0.019334f * r + 0.119193f * g + 0.950227f * b) / 1.088754f);
      const float L = Y > 0.008856f ? 116.0f * fy - 16.0f : 903.3f * Y;
      l_row[x] = L / 100.0f - 0.5f;
      a_row[x] = (500.0f * (fx - fy) + 128.0f) / 255.0f - 0.5f;
      b_row[x] = (200.0f * (fy - fz) + 128.0f) / 255.0f - 0.5f;
    }
  }
}

}  // namespace superion::vision::detail
