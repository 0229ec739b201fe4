#include "scale_filter.h"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "image_window.h"
#include "superion/vision/fhog.h"
#include "superion/vision/tracker.h"

namespace superion::vision::detail {
namespace {

constexpr int kScaleCellPx = 4;  // DSST's fHOG cell for the scale samples

// Sum over rows of conj(a) . b for two d x S complex matrices: the 1 x S filter response spectrum.
// A plain loop: d x S is small, and mulSpectrums + reduce would allocate a d x S product first.
cv::Mat summed_product(const cv::Mat& a, const cv::Mat& b) {
  cv::Mat sum = cv::Mat::zeros(1, a.cols, CV_32FC2);
  cv::Vec2f* out = sum.ptr<cv::Vec2f>();
  for (int r = 0; r < a.rows; ++r) {
    const cv::Vec2f* pa = a.ptr<cv::Vec2f>(r);
    const cv::Vec2f* pb = b.ptr<cv::Vec2f>(r);
    for (int c = 0; c < a.cols; ++c) {
      out[c][0] += pa[c][0] * pb[c][0] + pa[c][1] * pb[c][1];
      out[c][1] += pa[c][0] * pb[c][1] - pa[c][1] * pb[c][0];
    }
  }
  return sum;
}

}  // namespace

void ScaleFilter::init(const cv::Mat& frame, const cv::Point2d& centre, const cv::Size2d& target_size) {
  const int S = config_.sampled_scales;
  const int interpolated = config_.number_of_scales;
  base_size_ = target_size;
  // Fixed model area (the target's aspect), in whole fHOG cells (so that no pixel row or column
  // of the sample is left out of the features, which would shift it), at least one a side.
  const double f = std::sqrt(config_.model_area_px / (target_size.area()));
  model_size_ = {kScaleCellPx * std::max(1, int(std::lround(target_size.width * f / kScaleCellPx))),
                 kScaleCellPx * std::max(1, int(std::lround(target_size.height * f / kScaleCellPx)))};

  // The S sampled scales are a^(n S_i / S), n = -(S-1)/2 .. (S-1)/2, over the range of the S_i
  // interpolated ones a^m (fDSST; S = S_i is DSST). The label's width is DSST's, sigma_factor *
  // sqrt(S_i) steps of a, whatever the sampling.
  const double samples_per_step = double(S) / interpolated;
  factors_.create(1, S, CV_64F);
  cv::Mat labels(1, S, CV_32F);
  const double sigma = config_.sigma_factor * std::sqrt(double(interpolated)) * samples_per_step;  // in samples
  for (int i = 0; i < S; ++i) {
    const double n = double(i) - 0.5 * (S - 1);
    factors_.at<double>(i) = std::pow(config_.scale_step, n / samples_per_step);
    labels.at<float>(i) = float(std::exp(-0.5 * n * n / (sigma * sigma)));
  }
  interpolated_factors_.create(1, interpolated, CV_64F);
  interpolated_positions_.create(1, interpolated, CV_64F);
  for (int m = 0; m < interpolated; ++m) {
    const double e = double(m) - 0.5 * (interpolated - 1);
    interpolated_factors_.at<double>(m) = std::pow(config_.scale_step, e);
    interpolated_positions_.at<double>(m) = 0.5 * (S - 1) + e * samples_per_step;  // in samples
  }
  window_ = S >= 3 ? cv::Mat(1, S, CV_32F) : cv::Mat::ones(1, S, CV_32F);
  for (int i = 0; S >= 3 && i < S; ++i) window_.at<float>(i) = float(0.5 - 0.5 * std::cos(2.0 * CV_PI * (i + 1) / (S + 1)));
  cv::dft(labels, labels_spectrum_, cv::DFT_COMPLEX_OUTPUT | cv::DFT_ROWS);

  // The box stays at least kMinTrackedSidePx a side and inside the frame's size (DSST's bounds).
  const double smallest = std::min(target_size.width, target_size.height);
  min_scale_ = std::max(config_.min_scale, kMinTrackedSidePx / smallest);
  max_scale_ = std::min(config_.max_scale,
                        std::min(frame.cols / target_size.width, frame.rows / target_size.height));
  max_scale_ = std::max(max_scale_, min_scale_);

  numerator_.release();
  last_sample_.release();
  learn(frame, centre, 1.0);
}

void ScaleFilter::prepare_window(const cv::Mat& frame, const cv::Point2d& centre, double scale) {
  const int S = factors_.cols;
  const double largest = factors_.at<double>(S - 1);
  // Resample the largest window once to about model size x largest factor (area averaging), then
  // resample every scale's window out of it to the model size with an exact, sub-pixel affine map:
  // one expensive resize instead of S, and no rounding of the window sizes (2 % of a small model
  // is a fraction of a pixel).
  const cv::Size big_size{int(std::ceil(model_size_.width * largest)), int(std::ceil(model_size_.height * largest))};
  const ImageWindow big =
      sample_window(frame, centre, {base_size_.width * scale * largest, base_size_.height * scale * largest}, big_size);
  // Grey for fHOG; with a colour frame also the CIE Lab of each cell's mean colour (three colour
  // channels per cell, as in the translation filter).
  big_bgr_ = use_color_ ? big.pixels : cv::Mat();
  big_gray_ = big.pixels;
  if (big.pixels.channels() == 3) cv::cvtColor(big.pixels, big_gray_, cv::COLOR_BGR2GRAY);
  // Frame px per big px, per axis, and the big image's pixel of the (unrounded) centre.
  big_ratio_ = {big.size.width / big_gray_.cols, big.size.height / big_gray_.rows};
  big_centre_ = {0.5 * (big_gray_.cols - 1) + (centre.x - big.centre.x) / big_ratio_.x,
                 0.5 * (big_gray_.rows - 1) + (centre.y - big.centre.y) / big_ratio_.y};
  window_scale_ = scale;
}

void ScaleFilter::sample_column(int i) {
  const int S = factors_.cols;
  const double a = factors_.at<double>(i);
  // Model pixel u maps to big pixel cx + (u - (W - 1) / 2) * f: the window of base x scale x a
  // frame px spread over the model's W pixels.
  const double fx = base_size_.width * window_scale_ * a / big_ratio_.x / model_size_.width;
  const double fy = base_size_.height * window_scale_ * a / big_ratio_.y / model_size_.height;
  const cv::Point2d origin{big_centre_.x - fx * 0.5 * (model_size_.width - 1),
                           big_centre_.y - fy * 0.5 * (model_size_.height - 1)};
  resample_scaled(big_gray_, origin, {fx, fy}, model_size_, sample_);
  compute_fhog(sample_, kScaleCellPx, planes_);
  if (big_bgr_.channels() == 3) {
    resample_scaled(big_bgr_, origin, {fx, fy}, model_size_, sample_);
    cell_means(sample_, kScaleCellPx, cell_colors_);
    append_lab_planes(cell_colors_, planes_);
  }
  const int per_plane = int(planes_[0].total());
  const int channels = int(planes_.size());
  raw_.create(per_plane * channels, S, CV_32F);  // reallocates only on a new size
  for (int c = 0; c < channels; ++c) {
    const float* p = planes_[c].ptr<float>();
    for (int k = 0; k < per_plane; ++k) raw_.at<float>(c * per_plane + k, i) = p[k];
  }
}

const cv::Mat& ScaleFilter::sample_spectra(const cv::Mat& frame, const cv::Point2d& centre, double scale) {
  const int S = factors_.cols;
  prepare_window(frame, centre, scale);
  for (int i = 0; i < S; ++i) sample_column(i);
  // The Hann window over the scales, then the DFT of every feature row over the scale axis.
  features_.create(raw_.size(), CV_32F);
  for (int r = 0; r < raw_.rows; ++r) {
    const float* in = raw_.ptr<float>(r);
    float* out = features_.ptr<float>(r);
    for (int i = 0; i < S; ++i) out[i] = window_.at<float>(i) * in[i];
  }
  cv::dft(features_, spectra_, cv::DFT_COMPLEX_OUTPUT | cv::DFT_ROWS);
  return spectra_;
}

double ScaleFilter::estimate(const cv::Mat& frame, const cv::Point2d& centre, double scale) {
  if (numerator_.empty() || config_.sampled_scales < 2) return scale;
  const cv::Mat& z = sample_spectra(frame, centre, scale);
  last_sample_ = z;  // a view of spectra_: learn() runs before the next sample
  last_centre_ = centre;
  last_scale_ = scale;
  // Response y = F^-1{ sum_l conj(A^l) Z^l / (B + lambda) } (eq. 6).
  cv::Mat response_spectrum = summed_product(numerator_, z);
  std::vector<cv::Mat> parts;
  cv::split(denominator_, parts);
  const cv::Mat denominator = parts[0] + config_.lambda;  // B is real: sum of |F|^2
  cv::split(response_spectrum, parts);
  for (cv::Mat& p : parts) p /= denominator;
  cv::merge(parts, response_spectrum);
  if (factors_.cols == interpolated_factors_.cols) {  // every scale sampled (DSST)
    cv::Mat response;
    cv::idft(response_spectrum, response, cv::DFT_SCALE | cv::DFT_REAL_OUTPUT | cv::DFT_ROWS);
    cv::Point best;
    cv::minMaxLoc(response, nullptr, nullptr, nullptr, &best);
    return std::clamp(scale * factors_.at<double>(best.x), min_scale_, max_scale_);
  }
  // fDSST: the response's Fourier series (the band-limited interpolation of the S samples,
  // R_k for |k| <= (S-1)/2, S odd) evaluated at the interpolated scales' positions t:
  // y(t) = (R_0 + 2 sum_k Re(R_k e^{2 pi i k t / S})) / S.
  const int S = factors_.cols;
  const cv::Vec2f* R = response_spectrum.ptr<cv::Vec2f>();
  int best = 0;
  double best_value = -std::numeric_limits<double>::infinity();
  for (int m = 0; m < interpolated_factors_.cols; ++m) {
    const double t = interpolated_positions_.at<double>(m);
    double value = R[0][0];
    for (int k = 1; k <= (S - 1) / 2; ++k) {
      const double phase = 2.0 * CV_PI * k * t / S;
      value += 2.0 * (R[k][0] * std::cos(phase) - R[k][1] * std::sin(phase));
    }
    if (value > best_value) {
      best_value = value;
      best = m;
    }
  }
  return std::clamp(scale * interpolated_factors_.at<double>(best), min_scale_, max_scale_);
}

void ScaleFilter::learn(const cv::Mat& frame, const cv::Point2d& centre, double scale) {
  const bool same = !last_sample_.empty() && centre == last_centre_ && scale == last_scale_;
  const cv::Mat f = same ? last_sample_ : sample_spectra(frame, centre, scale);  // a header: shares the data
  last_sample_.release();
  // A = F . conj(G) per feature row, B = sum_l |F^l|^2, each interpolated with eta = learning_rate
  // (eq. 5a, 5b; the first frame takes them as they are).
  const cv::Mat denominator = summed_product(f, f);
  const bool first = numerator_.empty() || numerator_.size() != f.size();
  const float eta = first ? 1.0f : float(config_.learning_rate);
  if (first) numerator_.create(f.size(), CV_32FC2);
  const cv::Vec2f* g = labels_spectrum_.ptr<cv::Vec2f>();
  for (int r = 0; r < f.rows; ++r) {
    const cv::Vec2f* pf = f.ptr<cv::Vec2f>(r);
    cv::Vec2f* pa = numerator_.ptr<cv::Vec2f>(r);
    for (int c = 0; c < f.cols; ++c) {
      const cv::Vec2f fg{pf[c][0] * g[c][0] + pf[c][1] * g[c][1], pf[c][1] * g[c][0] - pf[c][0] * g[c][1]};
      pa[c] = first ? fg : (1.0f - eta) * pa[c] + eta * fg;
    }
  }
  if (first) {
    denominator_ = denominator;
  } else {
    cv::addWeighted(denominator_, 1.0 - eta, denominator, eta, 0.0, denominator_);
  }
}

}  // namespace superion::vision::detail
