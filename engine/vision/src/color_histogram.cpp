#include "color_histogram.h"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <optional>

namespace superion::vision::detail {
namespace {

// Whole-pixel bounds [first, last) of a box [lo, lo + size) (edge coordinates: pixel i spans
// [i, i + 1)), clipped to [0, n).
std::pair<int, int> pixel_span(double lo, double size, int n) {
  const int first = int(std::lround(lo));
  const int last = first + std::max(1, int(std::lround(size)));
  return {std::clamp(first, 0, n), std::clamp(last, 0, n)};
}

int wrapped(int i, int n) { return i > n / 2 ? i - n : i; }

}  // namespace

void ColorHistogram::bin_indices(const cv::Mat& patch, cv::Mat& out) const {
  CV_Assert(patch.depth() == CV_8U && (patch.channels() == 3 || patch.channels() == 1));
  std::array<int, 256> bin{};
  for (int v = 0; v < 256; ++v) bin[std::size_t(v)] = v * bins_ / 256;
  out.create(patch.size(), CV_32S);
  for (int y = 0; y < patch.rows; ++y) {
    int* o = out.ptr<int>(y);
    if (patch.channels() == 3) {
      const cv::Vec3b* p = patch.ptr<cv::Vec3b>(y);
      for (int x = 0; x < patch.cols; ++x) {
        o[x] = (bin[p[x][0]] * bins_ + bin[p[x][1]]) * bins_ + bin[p[x][2]];
      }
    } else {
      const uchar* p = patch.ptr<uchar>(y);
      for (int x = 0; x < patch.cols; ++x) o[x] = bin[p[x]];
    }
  }
}

void ColorHistogram::learn(const cv::Mat& patch, const cv::Rect2d& target, double rate, double inner_padding,
                           double background_grow) {
  bin_indices(patch, indices_);
  const int n = bin_count(patch.channels());
  fg_counts_.assign(std::size_t(n), 0.0f);
  bg_counts_.assign(std::size_t(n), 0.0f);

  // Regions (Staple): foreground = the target shrunk by inner_padding x the mean side (in total on
  // each axis), background = the target grown by the mean side, minus the target.
  const double mean_side = 0.5 * (target.width + target.height);
  const double shrink = inner_padding * mean_side;
  const cv::Point2d c{target.x + 0.5 * target.width, target.y + 0.5 * target.height};
  const double fw = std::max(1.0, target.width - shrink), fh = std::max(1.0, target.height - shrink);
  const double bw = target.width + background_grow * mean_side, bh = target.height + background_grow * mean_side;
  const auto [fx0, fx1] = pixel_span(c.x - 0.5 * fw, fw, patch.cols);
  const auto [fy0, fy1] = pixel_span(c.y - 0.5 * fh, fh, patch.rows);
  const auto [tx0, tx1] = pixel_span(target.x, target.width, patch.cols);
  const auto [ty0, ty1] = pixel_span(target.y, target.height, patch.rows);
  const auto [bx0, bx1] = pixel_span(c.x - 0.5 * bw, bw, patch.cols);
  const auto [by0, by1] = pixel_span(c.y - 0.5 * bh, bh, patch.rows);

  double fg_total = 0.0, bg_total = 0.0;
  for (int y = by0; y < by1; ++y) {
    const int* idx = indices_.ptr<int>(y);
    const bool in_target_rows = y >= ty0 && y < ty1;
    const bool in_fg_rows = y >= fy0 && y < fy1;
    for (int x = bx0; x < bx1; ++x) {
      if (in_fg_rows && x >= fx0 && x < fx1) {
        fg_counts_[std::size_t(idx[x])] += 1.0f;
        fg_total += 1.0;
      }
      if (!(in_target_rows && x >= tx0 && x < tx1)) {
        bg_counts_[std::size_t(idx[x])] += 1.0f;
        bg_total += 1.0;
      }
    }
  }
  // A region without pixels (target covering the whole patch) leaves that histogram as it was.
  const bool first = foreground_.empty() || channels_ != patch.channels();
  if (first) {
    channels_ = patch.channels();
    foreground_.assign(std::size_t(n), 0.0f);
    background_.assign(std::size_t(n), 0.0f);
  }
  const auto blend = [&](std::vector<float>& model, const std::vector<float>& counts, double total) {
    if (total <= 0.0) return;
    const float eta = first ? 1.0f : float(rate);
    const float inv = float(1.0 / total);
    for (std::size_t b = 0; b < model.size(); ++b) model[b] = (1.0f - eta) * model[b] + eta * counts[b] * inv;
  };
  blend(foreground_, fg_counts_, fg_total);
  blend(background_, bg_counts_, bg_total);
}

void ColorHistogram::likelihood(const cv::Mat& patch, cv::Mat& out) const {
  CV_Assert(!empty() && patch.channels() == channels_);
  bin_indices(patch, indices_);
  out.create(patch.size(), CV_32F);
  for (int y = 0; y < patch.rows; ++y) {
    const int* idx = indices_.ptr<int>(y);
    float* o = out.ptr<float>(y);
    for (int x = 0; x < patch.cols; ++x) {
      const float f = foreground_[std::size_t(idx[x])], b = background_[std::size_t(idx[x])];
      const float sum = f + b;
      o[x] = sum > 0.0f ? f / sum : 0.0f;
    }
  }
}

cv::Mat box_mean_scores(const cv::Mat& integral, const cv::Point2d& centre, const cv::Size2d& box, int cell_px,
                        const cv::Size& cells) {
  CV_Assert(integral.type() == CV_64F && integral.rows > 1 && integral.cols > 1 && cell_px > 0);
  const cv::Size map{integral.cols - 1, integral.rows - 1};
  const int bw = std::max(1, int(std::lround(box.width)));
  const int bh = std::max(1, int(std::lround(box.height)));
  const double inv_area = 1.0 / (double(bw) * bh);
  // Whole-pixel start of a box of n pixels centred at pixel-centre coordinate c: c - (n - 1) / 2.
  std::vector<int> x0(std::size_t(cells.width)), x1(std::size_t(cells.width));
  for (int c = 0; c < cells.width; ++c) {
    const int first = int(std::lround(centre.x + double(wrapped(c, cells.width) * cell_px) - 0.5 * (bw - 1)));
    x0[std::size_t(c)] = std::clamp(first, 0, map.width);
    x1[std::size_t(c)] = std::clamp(first + bw, 0, map.width);
  }
  cv::Mat scores(cells, CV_32F);
  for (int r = 0; r < cells.height; ++r) {
    const int first = int(std::lround(centre.y + double(wrapped(r, cells.height) * cell_px) - 0.5 * (bh - 1)));
    const int y0 = std::clamp(first, 0, map.height), y1 = std::clamp(first + bh, 0, map.height);
    const double* top = integral.ptr<double>(y0);
    const double* bottom = integral.ptr<double>(y1);
    float* out = scores.ptr<float>(r);
    for (int c = 0; c < cells.width; ++c) {
      const int a = x0[std::size_t(c)], b = x1[std::size_t(c)];
      out[c] = float((bottom[b] - bottom[a] - top[b] + top[a]) * inv_area);
    }
  }
  return scores;
}

double best_box_factor(const cv::Mat& integral, const cv::Point2d& centre, const cv::Size2d& size, int steps,
                       double step) {
  CV_Assert(integral.type() == CV_64F && integral.rows > 1 && integral.cols > 1 && steps >= 0 && step > 1.0);
  const cv::Size map{integral.cols - 1, integral.rows - 1};
  // Sum and pixel count of the box of w x h px centred at `centre`, clipped to the map.
  auto box_sum = [&](double w, double h, double& count) {
    const int x0 = std::clamp(int(std::lround(centre.x + 0.5 - 0.5 * w)), 0, map.width);
    const int x1 = std::clamp(int(std::lround(centre.x + 0.5 + 0.5 * w)), 0, map.width);
    const int y0 = std::clamp(int(std::lround(centre.y + 0.5 - 0.5 * h)), 0, map.height);
    const int y1 = std::clamp(int(std::lround(centre.y + 0.5 + 0.5 * h)), 0, map.height);
    count = double(x1 - x0) * double(y1 - y0);
    return integral.at<double>(y1, x1) - integral.at<double>(y0, x1) - integral.at<double>(y1, x0) +
           integral.at<double>(y0, x0);
  };
  auto contrast = [&](double factor) -> std::optional<double> {
    const double w = size.width * factor, h = size.height * factor, grow = 0.5 * (w + h);
    double inner_count = 0.0, outer_count = 0.0;
    const double inner = box_sum(w, h, inner_count), outer = box_sum(w + grow, h + grow, outer_count);
    if (inner_count < 1.0 || outer_count - inner_count < 1.0) return std::nullopt;
    return inner / inner_count - (outer - inner) / (outer_count - inner_count);
  };
  double best = 1.0;
  std::optional<double> best_contrast = contrast(1.0);
  for (int k = -steps; k <= steps; ++k) {
    if (k == 0) continue;
    const double factor = std::pow(step, k);
    const std::optional<double> c = contrast(factor);
    if (c && (!best_contrast || *c > *best_contrast)) {
      best_contrast = c;
      best = factor;
    }
  }
  return best;
}

}  // namespace superion::vision::detail
