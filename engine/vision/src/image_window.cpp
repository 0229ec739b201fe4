#include "image_window.h"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <vector>

#include "superion/vision/quad.h"

namespace superion::vision::detail {

namespace {

// One axis of area averaging (OpenCV's INTER_AREA): output pixel d covers [d s, (d + 1) s) of the
// window's pixels, s = window / out; each window pixel weighs its overlap. A window pixel is
// frame pixel clamp(origin + i, 0, frame - 1) (the replicated border), so the taps name frame
// pixels and the border is never built.
struct AreaTaps {
  std::vector<int> first;      // per output pixel: its first tap in `index` / `weight`
  std::vector<int> index;      // frame pixel
  std::vector<float> weight;
};

AreaTaps area_taps(int origin, int window, int out, int frame) {
  AreaTaps t;
  t.first.reserve(std::size_t(out) + 1);
  const double scale = double(window) / out;
  const auto add = [&](int i, double w) {
    const int f = std::clamp(origin + i, 0, frame - 1);
    if (int(t.index.size()) > t.first.back() && t.index.back() == f) {
      t.weight.back() += float(w);  // the border: one frame pixel, many window pixels
    } else {
      t.index.push_back(f);
      t.weight.push_back(float(w));
    }
  };
  for (int d = 0; d < out; ++d) {
    t.first.push_back(int(t.index.size()));
    const double from = d * scale, to = std::min(from + scale, double(window));
    const double cell = to - from;
    const int i0 = int(std::ceil(from)), i1 = int(std::floor(to));
    if (i0 - from > 1e-3) add(i0 - 1, (i0 - from) / cell);
    for (int i = i0; i < i1; ++i) add(i, 1.0 / cell);
    if (to - i1 > 1e-3 && i1 < window) add(i1, (to - i1) / cell);
  }
  t.first.push_back(int(t.index.size()));
  return t;
}

// Area averaging of the window (x0, y0, width, height) of an 8-bit frame to out_size, reading
// only frame pixels: the cost follows the part of the window inside the frame and the output,
// not the window. Down the columns first (contiguous, vectorised), then across.
template <int Channels>
void area_resample(const cv::Mat& frame, const AreaTaps& tx, const AreaTaps& ty, cv::Mat& out) {
  const int c0 = *std::min_element(tx.index.begin(), tx.index.end());
  const int c1 = *std::max_element(tx.index.begin(), tx.index.end());
  const int span = (c1 - c0 + 1) * Channels;
  thread_local std::vector<float> down;
  down.resize(std::size_t(span));
  for (int d = 0; d < out.rows; ++d) {
    std::fill(down.begin(), down.end(), 0.0F);
    float* acc = down.data();
    for (int k = ty.first[std::size_t(d)]; k < ty.first[std::size_t(d) + 1]; ++k) {
      const std::uint8_t* src = frame.ptr<std::uint8_t>(ty.index[std::size_t(k)]) + std::ptrdiff_t(c0) * Channels;
      const float w = ty.weight[std::size_t(k)];
      for (int i = 0; i < span; ++i) acc[i] += w * float(src[i]);
    }
    std::uint8_t* o = out.ptr<std::uint8_t>(d);
    for (int x = 0; x < out.cols; ++x) {
      float sum[Channels] = {};
      for (int k = tx.first[std::size_t(x)]; k < tx.first[std::size_t(x) + 1]; ++k) {
        const float* p = acc + std::ptrdiff_t(tx.index[std::size_t(k)] - c0) * Channels;
        const float w = tx.weight[std::size_t(k)];
        for (int c = 0; c < Channels; ++c) sum[c] += w * p[c];
      }
      for (int c = 0; c < Channels; ++c) o[x * Channels + c] = cv::saturate_cast<std::uint8_t>(sum[c]);
    }
  }
}

void area_resample(const cv::Mat& frame, int x0, int y0, int width, int height, const cv::Size& out_size, cv::Mat& out) {
  const AreaTaps tx = area_taps(x0, width, out_size.width, frame.cols);
  const AreaTaps ty = area_taps(y0, height, out_size.height, frame.rows);
  out.create(out_size, frame.type());
  switch (frame.channels()) {
    case 1: area_resample<1>(frame, tx, ty, out); break;
    case 3: area_resample<3>(frame, tx, ty, out); break;
    case 4: area_resample<4>(frame, tx, ty, out); break;
    default: CV_Error(cv::Error::StsBadArg, "area_resample: 1, 3 or 4 channels");
  }
}

}  // namespace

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
  ImageWindow out;
  out.centre = {x0 + 0.5 * (width - 1), y0 + 0.5 * (height - 1)};
  out.size = {double(width), double(height)};
  // Area averaging only when shrinking by 2 or more (below 2x bilinear's aliasing is small). It
  // reads the frame's pixels in place, the replicated border included, without building the
  // window: for the engine's simulated target (a 326x482 window to 108x160) 0.2 ms, where the
  // bordered copy and OpenCV's general INTER_AREA took 0.5-1.0 ms (docs/engine.md, "Latency").
  const bool shrinking = 2 * out_size.width <= width && 2 * out_size.height <= height;
  const int channels = frame.channels();
  if (shrinking && inside.area() > 0 && frame.depth() == CV_8U && (channels == 1 || channels == 3 || channels == 4)) {
    area_resample(frame, x0, y0, width, height, out_size, out.pixels);
    return out;
  }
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
  if (crop.size() == out_size) {
    out.pixels = crop.clone();
  } else {
    cv::resize(crop, out.pixels, out_size, 0, 0, shrinking ? cv::INTER_AREA : cv::INTER_LINEAR);
  }
  return out;
}

ImageWindow sample_window(const cv::Mat& frame, const cv::Point2d& centre, const cv::Size2d& size,
                          const cv::Size& out_size, double angle) {
  if (angle == 0.0) return sample_window(frame, centre, size, out_size);
  CV_Assert(!frame.empty() && out_size.width > 0 && out_size.height > 0 && size.width > 0.0 && size.height > 0.0);
  const double c = std::cos(angle), s = std::sin(angle);
  // Output px per frame px along the window's own axes. The upright window that holds the turned
  // one, in whole frame pixels (a pixel more each way for the bilinear taps), is taken as it is
  // unless the output shrinks it by 2 or more, as sample_window itself does; then it is area
  // averaged to the finer of the two axes' resolutions first. So the turn's bilinear map is the
  // only interpolation, and a turn near 0 gives the upright window's pixels. (Resampling it to a
  // size rounded up from the turned box's bounds interpolated twice: a turn of 1e-7 rad blurred
  // the window by about a pixel, enough to change the trackers' results on small targets.)
  const double sx = out_size.width / size.width, sy = out_size.height / size.height;
  const double rho = std::max(sx, sy);
  const bool shrinking = rho <= 0.5;
  const double r = shrinking ? rho : 1.0;
  const cv::Size2d upright = bounding_size(size, angle) + cv::Size2d{2.0 / r, 2.0 / r};
  const cv::Size whole{std::max(1, int(std::ceil(upright.width))), std::max(1, int(std::ceil(upright.height)))};
  const ImageWindow big = sample_window(
      frame, centre, whole,
      shrinking ? cv::Size{std::max(1, int(std::ceil(whole.width * r))), std::max(1, int(std::ceil(whole.height * r)))}
                : whole);
  // Frame px per big px, and the big pixel of `centre`.
  const double rx = big.size.width / big.pixels.cols, ry = big.size.height / big.pixels.rows;
  const cv::Point2d at{0.5 * (big.pixels.cols - 1) + (centre.x - big.centre.x) / rx,
                       0.5 * (big.pixels.rows - 1) + (centre.y - big.centre.y) / ry};
  // Output pixel (u, v) lies (u - (W - 1) / 2) / sx, (v - (H - 1) / 2) / sy frame px from the centre
  // along the turned axes: (c, s) and (-s, c) in the frame.
  const double a = c / (sx * rx), b = -s / (sy * rx), d = s / (sx * ry), e = c / (sy * ry);
  const double u0 = 0.5 * (out_size.width - 1), v0 = 0.5 * (out_size.height - 1);
  const cv::Matx23d to_big(a, b, at.x - a * u0 - b * v0, d, e, at.y - d * u0 - e * v0);
  ImageWindow out;
  resample_affine(big.pixels, to_big, out_size, out.pixels);
  out.centre = centre;
  out.size = size;
  return out;
}

namespace {

// One axis of bilinear interpolation: output pixel u reads source pixels i0[u] and i1[u] (clamped:
// the replicated border) with weight w[u] on i1.
struct LinearTaps {
  std::vector<int> i0, i1;
  std::vector<float> w;
};

void linear_taps(double origin, double step, int out, int size, LinearTaps& t) {
  t.i0.resize(std::size_t(out));
  t.i1.resize(std::size_t(out));
  t.w.resize(std::size_t(out));
  for (int u = 0; u < out; ++u) {
    const double x = origin + step * u;
    const double f = std::floor(x);
    const int i = int(f);
    t.i0[std::size_t(u)] = std::clamp(i, 0, size - 1);
    t.i1[std::size_t(u)] = std::clamp(i + 1, 0, size - 1);
    t.w[std::size_t(u)] = float(x - f);
  }
}

template <int Channels>
void resample_scaled(const cv::Mat& src, const LinearTaps& tx, const LinearTaps& ty, cv::Mat& out) {
  for (int v = 0; v < out.rows; ++v) {
    const std::uint8_t* r0 = src.ptr<std::uint8_t>(ty.i0[std::size_t(v)]);
    const std::uint8_t* r1 = src.ptr<std::uint8_t>(ty.i1[std::size_t(v)]);
    const float wy = ty.w[std::size_t(v)];
    std::uint8_t* o = out.ptr<std::uint8_t>(v);
    for (int u = 0; u < out.cols; ++u) {
      const int a = tx.i0[std::size_t(u)] * Channels, b = tx.i1[std::size_t(u)] * Channels;
      const float wx = tx.w[std::size_t(u)];
      for (int c = 0; c < Channels; ++c) {
        const float top = float(r0[a + c]) + wx * (float(r0[b + c]) - float(r0[a + c]));
        const float bottom = float(r1[a + c]) + wx * (float(r1[b + c]) - float(r1[a + c]));
        o[u * Channels + c] = cv::saturate_cast<std::uint8_t>(top + wy * (bottom - top));
      }
    }
  }
}

template <int Channels>
void cell_means(const cv::Mat& image, int cell, cv::Mat& out) {
  const float inv_area = 1.0f / float(cell * cell);
  thread_local std::vector<int> sums;
  sums.resize(std::size_t(out.cols) * Channels);
  for (int cy = 0; cy < out.rows; ++cy) {
    std::fill(sums.begin(), sums.end(), 0);
    for (int y = cy * cell; y < (cy + 1) * cell; ++y) {
      const std::uint8_t* row = image.ptr<std::uint8_t>(y);
      for (int cx = 0; cx < out.cols; ++cx) {
        const std::uint8_t* p = row + std::ptrdiff_t(cx) * cell * Channels;
        for (int k = 0; k < cell; ++k) {
          for (int c = 0; c < Channels; ++c) sums[std::size_t(cx) * Channels + c] += p[k * Channels + c];
        }
      }
    }
    std::uint8_t* o = out.ptr<std::uint8_t>(cy);
    // Rounded as OpenCV's area resize by a whole factor rounds (half to even).
    for (std::size_t i = 0; i < sums.size(); ++i) o[i] = cv::saturate_cast<std::uint8_t>(float(sums[i]) * inv_area);
  }
}

}  // namespace

void resample_scaled(const cv::Mat& src, const cv::Point2d& origin, const cv::Point2d& step, const cv::Size& out_size,
                     cv::Mat& out) {
  CV_Assert(!src.empty() && src.depth() == CV_8U && (src.channels() == 1 || src.channels() == 3));
  CV_Assert(out_size.width > 0 && out_size.height > 0);
  thread_local LinearTaps tx, ty;
  linear_taps(origin.x, step.x, out_size.width, src.cols, tx);
  linear_taps(origin.y, step.y, out_size.height, src.rows, ty);
  out.create(out_size, src.type());
  if (src.channels() == 1) {
    resample_scaled<1>(src, tx, ty, out);
  } else {
    resample_scaled<3>(src, tx, ty, out);
  }
}

namespace {

// The rows of resample_affine. Inside: every output pixel's four taps lie in the source, so the
// clamps (the replicated border) are left out; the taps and weights are the same either way.
template <int Channels, bool Inside>
void affine_rows(const cv::Mat& src, const cv::Matx23d& m, cv::Mat& out) {
  const std::ptrdiff_t step = std::ptrdiff_t(src.step[0]);
  const std::uint8_t* base = src.ptr<std::uint8_t>();
  for (int v = 0; v < out.rows; ++v) {
    std::uint8_t* o = out.ptr<std::uint8_t>(v);
    double x = m(0, 1) * v + m(0, 2), y = m(1, 1) * v + m(1, 2);
    for (int u = 0; u < out.cols; ++u, x += m(0, 0), y += m(1, 0)) {
      // Inside, x and y are positive: truncation is the floor (std::floor is a library call on
      // the baseline x86-64 target, a third of the time here).
      const int i = Inside ? int(x) : int(std::floor(x)), j = Inside ? int(y) : int(std::floor(y));
      const float wx = float(x - i), wy = float(y - j);
      const std::uint8_t *p00, *p01, *p10, *p11;
      if constexpr (Inside) {
        p00 = base + j * step + std::ptrdiff_t(i) * Channels;
        p01 = p00 + Channels;
        p10 = p00 + step;
        p11 = p10 + Channels;
      } else {
        const int x0 = std::clamp(i, 0, src.cols - 1), x1 = std::clamp(i + 1, 0, src.cols - 1);
        const int y0 = std::clamp(j, 0, src.rows - 1), y1 = std::clamp(j + 1, 0, src.rows - 1);
        p00 = base + y0 * step + std::ptrdiff_t(x0) * Channels;
        p01 = base + y0 * step + std::ptrdiff_t(x1) * Channels;
        p10 = base + y1 * step + std::ptrdiff_t(x0) * Channels;
        p11 = base + y1 * step + std::ptrdiff_t(x1) * Channels;
      }
      for (int k = 0; k < Channels; ++k) {
        const float a = p00[k], b = p01[k], c = p10[k], d = p11[k];
        const float top = a + wx * (b - a), bottom = c + wx * (d - c);
        o[u * Channels + k] = cv::saturate_cast<std::uint8_t>(top + wy * (bottom - top));
      }
    }
  }
}

}  // namespace

void resample_affine(const cv::Mat& src, const cv::Matx23d& m, const cv::Size& out_size, cv::Mat& out) {
  CV_Assert(!src.empty() && src.depth() == CV_8U && (src.channels() == 1 || src.channels() == 3));
  CV_Assert(out_size.width > 0 && out_size.height > 0);
  out.create(out_size, src.type());
  // The map is affine, so its extremes are at the output's corners: inside when all four map to
  // [0, size - 1) on both axes (a margin of a hundredth of a pixel for the rounding of the
  // accumulated position).
  bool inside = true;
  for (const cv::Point2d corner : {cv::Point2d{0, 0}, cv::Point2d{double(out_size.width - 1), 0},
                                   cv::Point2d{0, double(out_size.height - 1)},
                                   cv::Point2d{double(out_size.width - 1), double(out_size.height - 1)}}) {
    const double x = m(0, 0) * corner.x + m(0, 1) * corner.y + m(0, 2);
    const double y = m(1, 0) * corner.x + m(1, 1) * corner.y + m(1, 2);
    inside = inside && x >= 0.01 && y >= 0.01 && x < src.cols - 1.01 && y < src.rows - 1.01;
  }
  if (src.channels() == 1) {
    inside ? affine_rows<1, true>(src, m, out) : affine_rows<1, false>(src, m, out);
  } else {
    inside ? affine_rows<3, true>(src, m, out) : affine_rows<3, false>(src, m, out);
  }
}

void cell_means(const cv::Mat& image8, int cell, cv::Mat& out) {
  CV_Assert(image8.depth() == CV_8U && (image8.channels() == 1 || image8.channels() == 3) && cell >= 1);
  CV_Assert(!image8.empty() && image8.cols % cell == 0 && image8.rows % cell == 0);
  out.create(image8.rows / cell, image8.cols / cell, image8.type());
  if (image8.channels() == 1) {
    cell_means<1>(image8, cell, out);
  } else {
    cell_means<3>(image8, cell, out);
  }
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

// The cube root of t in (0.008856, 1.1] (lab_f's range): a first guess from the float's exponent
// bits (dividing the biased exponent by three), then Newton steps, each of which squares the
// relative error: 3 % -> 1e-3 -> 1e-6 -> float precision. About a fifth of std::cbrt's cost, which
// handles every float.
float cube_root(float t) {
  std::uint32_t bits = 0;
  std::memcpy(&bits, &t, sizeof bits);
  bits = bits / 3 + 709921077u;  // (127 - 127 / 3) << 23, corrected for the mantissa's mean
  float y = 0.0f;
  std::memcpy(&y, &bits, sizeof y);
  for (int i = 0; i < 3; ++i) y = y - (y * y * y - t) / (3.0f * y * y);
  return y;
}

// CIE's f(t) of the L*a*b* definition.
float lab_f(float t) { return t > 0.008856f ? cube_root(t) : 7.787f * t + 16.0f / 116.0f; }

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
