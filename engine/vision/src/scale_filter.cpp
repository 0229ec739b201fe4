#include "scale_filter.h"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <limits>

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

// spectra (d x K complex) = features (d x S) x dft (S x 2K), row by row. Width = 2K known at compile
// time keeps a row's accumulators in registers (twice as fast as a runtime width); 0: any width.
template <int Width>
void scale_spectra(const cv::Mat& features, const cv::Mat& dft, cv::Mat& spectra) {
  constexpr int kMaxWidth = 2 * ((65 + 1) / 2);  // S <= 65
  const int width = Width > 0 ? Width : dft.cols;
  CV_Assert(dft.cols == width && width <= kMaxWidth);
  for (int r = 0; r < features.rows; ++r) {
    const float* __restrict in = features.ptr<float>(r);
    float acc[Width > 0 ? Width : kMaxWidth] = {};
    for (int i = 0; i < dft.rows; ++i) {
      const float v = in[i];
      const float* __restrict m = dft.ptr<float>(i);
      for (int k = 0; k < width; ++k) acc[k] += v * m[k];
    }
    std::copy_n(acc, width, spectra.ptr<float>(r));
  }
}

}  // namespace

void ScaleFilter::init(const cv::Mat& frame, const cv::Point2d& centre, const cv::Size2d& target_size, double angle) {
  const int S = config_.sampled_scales;
  const int interpolated = config_.number_of_scales;
  base_size_ = target_size;
  // The model area (the target's aspect): a fraction of the target's own area within
  // [model_area_px, max_model_area_px] (DSST: a fixed 512 px), in whole fHOG cells (so that no pixel
  // row or column of the sample is left out of the features, which would shift it), at least one a
  // side.
  const double area =
      std::clamp(config_.model_area_fraction * target_size.area(), config_.model_area_px, config_.max_model_area_px);
  const double f = std::sqrt(area / target_size.area());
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
  // The DFT over the scale axis as a matrix (S x 2K, K = (S + 1) / 2): column 2k, 2k + 1 of row i
  // hold w_i cos(2 pi i k / S) and -w_i sin(2 pi i k / S), w the Hann window over the scales. The
  // samples are real, so the K non-negative frequencies are the whole spectrum (X_{S-k} =
  // conj(X_k)); a product by this small matrix costs a third of cv::dft's row transforms of this
  // odd length, and everything after works on half the columns.
  const int K = (S + 1) / 2;
  dft_matrix_.create(S, 2 * K, CV_32F);
  for (int i = 0; i < S; ++i) {
    const double w = S >= 3 ? 0.5 - 0.5 * std::cos(2.0 * CV_PI * (i + 1) / (S + 1)) : 1.0;
    for (int k = 0; k < K; ++k) {
      const double phase = 2.0 * CV_PI * double(i) * k / S;
      dft_matrix_.at<float>(i, 2 * k) = float(w * std::cos(phase));
      dft_matrix_.at<float>(i, 2 * k + 1) = float(-w * std::sin(phase));
    }
  }
  cv::Mat labels_spectrum;
  cv::dft(labels, labels_spectrum, cv::DFT_COMPLEX_OUTPUT | cv::DFT_ROWS);
  labels_spectrum_ = labels_spectrum.colRange(0, K).clone();

  if (axis_ == Axis::rotation) {
    // The turn is bounded by max_angle; the furthest sample's turn sizes the prepared window.
    min_scale_ = -max_angle_;
    max_scale_ = max_angle_;
    largest_turn_ = std::log(factors_.at<double>(S - 1));
  } else {
    // The box stays at least kMinTrackedSidePx a side and inside the frame's size (DSST's bounds).
    const double smallest = std::min(target_size.width, target_size.height);
    min_scale_ = std::max(config_.min_scale, kMinTrackedSidePx / smallest);
    max_scale_ = std::min(config_.max_scale,
                          std::min(frame.cols / target_size.width, frame.rows / target_size.height));
    max_scale_ = std::max(max_scale_, min_scale_);
  }

  numerator_.release();
  last_sample_.release();
  learn(frame, centre, 1.0, angle);
  if (anchor_weight_ > 0.0) {
    first_numerator_ = numerator_.clone();
    first_denominator_ = denominator_.clone();
  }
}

void ScaleFilter::prepare_window(const cv::Mat& frame, const cv::Point2d& centre, double scale, double angle) {
  const int S = factors_.cols;
  // Resample the largest window once to about model size x largest factor (area averaging), then
  // resample every scale's window out of it to the model size with an exact, sub-pixel affine map:
  // one expensive resize instead of S, and no rounding of the window sizes (2 % of a small model
  // is a fraction of a pixel). For the rotation: the window that holds the box at its furthest
  // turn, a pixel more each way for the bilinear taps. Both in the axes of the target at `angle`.
  cv::Size2d grown{factors_.at<double>(S - 1), factors_.at<double>(S - 1)};
  if (axis_ == Axis::rotation) {
    const cv::Size2d turned = bounding_size(model_size_, largest_turn_);
    grown = {(turned.width + 2.0) / model_size_.width, (turned.height + 2.0) / model_size_.height};
  }
  const cv::Size big_size{int(std::ceil(model_size_.width * grown.width)),
                          int(std::ceil(model_size_.height * grown.height))};
  const ImageWindow big = sample_window(
      frame, centre, {base_size_.width * scale * grown.width, base_size_.height * scale * grown.height}, big_size, angle);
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
  const double a = axis_ == Axis::scale ? factors_.at<double>(i) : 1.0;
  // Model pixel u maps to big pixel cx + (u - (W - 1) / 2) * f: the window of base x scale x a
  // frame px spread over the model's W pixels.
  const double fx = base_size_.width * window_scale_ * a / big_ratio_.x / model_size_.width;
  const double fy = base_size_.height * window_scale_ * a / big_ratio_.y / model_size_.height;
  const double u0 = 0.5 * (model_size_.width - 1), v0 = 0.5 * (model_size_.height - 1);
  // The rotation's sample: the same window turned by this sample's angle about the centre.
  const double turn = axis_ == Axis::rotation ? std::log(factors_.at<double>(i)) : 0.0;
  const double cos_t = std::cos(turn), sin_t = std::sin(turn);
  const double ma = cos_t * fx, mb = -sin_t * fy * big_ratio_.y / big_ratio_.x,
               md = sin_t * fx * big_ratio_.x / big_ratio_.y, me = cos_t * fy;
  const cv::Matx23d turned(ma, mb, big_centre_.x - ma * u0 - mb * v0, md, me, big_centre_.y - md * u0 - me * v0);
  const auto resample = [&](const cv::Mat& big) {
    if (axis_ == Axis::rotation) {
      resample_affine(big, turned, model_size_, sample_);
    } else {
      resample_scaled(big, {big_centre_.x - fx * u0, big_centre_.y - fy * v0}, {fx, fy}, model_size_, sample_);
    }
  };
  resample(big_gray_);
  compute_fhog(sample_, kScaleCellPx, planes_);
  if (big_bgr_.channels() == 3) {
    resample(big_bgr_);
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

const cv::Mat& ScaleFilter::sample_spectra(const cv::Mat& frame, const cv::Point2d& centre, double scale,
                                           double angle) {
  const int S = factors_.cols;
  prepare_window(frame, centre, scale, angle);
  for (int i = 0; i < S; ++i) sample_column(i);
  // The Hann window over the scales and the DFT of every feature row over the scale axis, in one
  // product by dft_matrix_.
  spectra_.create(raw_.rows, dft_matrix_.cols / 2, CV_32FC2);
  switch (dft_matrix_.cols) {  // the accumulators in registers for the usual S (33: DSST, 17: fDSST)
    case 34: scale_spectra<34>(raw_, dft_matrix_, spectra_); break;
    case 18: scale_spectra<18>(raw_, dft_matrix_, spectra_); break;
    default: scale_spectra<0>(raw_, dft_matrix_, spectra_); break;
  }
  return spectra_;
}

double ScaleFilter::estimate(const cv::Mat& frame, const cv::Point2d& centre, double scale, double angle) {
  const double current = axis_ == Axis::scale ? scale : angle;
  if (numerator_.empty() || config_.sampled_scales < 2) return current;
  const cv::Mat& z = sample_spectra(frame, centre, scale, angle);
  last_sample_ = z;  // a view of spectra_: learn() runs before the next sample
  last_centre_ = centre;
  last_scale_ = scale;
  last_angle_ = angle;
  // Response y = F^-1{ sum_l conj(A^l) Z^l / (B + lambda) } (eq. 6), on the K non-negative
  // frequencies R_k (B is real: a sum of |F|^2).
  cv::Mat response_spectrum = summed_product(numerator_, z);
  cv::Vec2f* R = response_spectrum.ptr<cv::Vec2f>();
  const cv::Vec2f* B = denominator_.ptr<cv::Vec2f>();
  for (int k = 0; k < response_spectrum.cols; ++k) R[k] /= B[k][0] + float(config_.lambda);
  if (anchor_weight_ > 0.0) {
    // The first model's response, mixed in: (1 - w) adaptive + w first.
    const cv::Mat first = summed_product(first_numerator_, z);
    const cv::Vec2f* F = first.ptr<cv::Vec2f>();
    const cv::Vec2f* B0 = first_denominator_.ptr<cv::Vec2f>();
    const float w = float(anchor_weight_);
    for (int k = 0; k < response_spectrum.cols; ++k) R[k] = (1.0f - w) * R[k] + w * F[k] / (B0[k][0] + float(config_.lambda));
  }
  // The response's Fourier series (the band-limited interpolation of the S samples, R_k for
  // |k| <= (S-1)/2, S odd, R_{-k} = conj(R_k)) evaluated at every scale's position t, in samples:
  // y(t) = (R_0 + 2 sum_k Re(R_k e^{2 pi i k t / S})) / S. At whole t (every scale sampled: DSST)
  // this is the inverse DFT; between samples (fDSST), its interpolation.
  const int S = factors_.cols;
  const auto response_at = [&](int m) {
    const double t = interpolated_positions_.at<double>(m);
    double value = R[0][0];
    for (int k = 1; k <= (S - 1) / 2; ++k) {
      const double phase = 2.0 * CV_PI * k * t / S;
      value += 2.0 * (R[k][0] * std::cos(phase) - R[k][1] * std::sin(phase));
    }
    return value;
  };
  const int count = interpolated_factors_.cols;
  // The current value (the middle) unless another is strictly better: a flat response (a window
  // without features) or a NaN one leaves the scale and the angle as they are.
  int best = count / 2;
  double best_value = response_at(best);
  if (!std::isfinite(best_value)) return current;
  for (int m = 0; m < count; ++m) {
    const double value = response_at(m);
    if (value > best_value) {
      best_value = value;
      best = m;
    }
  }
  // Below a step: the vertex of the parabola through the peak and its two neighbours, in steps of
  // a (within half a step of the peak; none at the ends of the range or without a maximum there).
  double steps = 0.0;
  if (config_.refine_peak && best > 0 && best + 1 < count) {
    const double left = response_at(best - 1), right = response_at(best + 1);
    const double curvature = left - 2.0 * best_value + right;
    if (curvature < 0.0) steps = std::clamp(0.5 * (left - right) / curvature, -0.5, 0.5);
  }
  const double factor = interpolated_factors_.at<double>(best) * std::pow(config_.scale_step, steps);
  return clamp(axis_ == Axis::scale ? scale * factor : angle + std::log(factor));
}

void ScaleFilter::learn(const cv::Mat& frame, const cv::Point2d& centre, double scale, double angle) {
  // The last estimate's sample, taken at the same centre, serves when the scale is the same or,
  // with the refined peak, within half a step of it: the label is then centred where the new scale
  // lies among the sample's scales instead of on its middle one. (Resampling on every change below
  // a step doubles the filter's work on most frames; reusing the sample for a whole step's change
  // or more lost accuracy, docs/vision.md.)
  // Along the other quantity the sample must be the same: the scale exactly (the rotation filter
  // runs after the scale's estimate, at the new scale), the angle within kSameTurn (the scale's
  // estimate runs before the rotation's, whose refined angle moves a little on most frames; the
  // features of a box turned by a degree differ little, and sampling again would double the scale
  // filter's work).
  constexpr double kSameTurn = CV_PI / 180.0;
  const bool scale_axis = axis_ == Axis::scale;
  const double moved = scale_axis ? std::log(scale / last_scale_) : angle - last_angle_;
  const double steps = last_sample_.empty() ? 0.0 : moved / std::log(config_.scale_step);
  const bool same_other = scale_axis ? std::abs(angle - last_angle_) <= kSameTurn : scale == last_scale_;
  const bool reuse = !last_sample_.empty() && centre == last_centre_ && same_other &&
                     (moved == 0.0 || (config_.refine_peak && std::abs(steps) <= 0.5));
  const cv::Mat f = reuse ? last_sample_ : sample_spectra(frame, centre, scale, angle);  // a header: shares the data
  last_sample_.release();
  const double shift = reuse ? steps * factors_.cols / config_.number_of_scales : 0.0;  // in samples
  if (shift != 0.0) {
    // The label moved by `shift` samples: its spectrum times e^{-2 pi i k shift / S}.
    shifted_labels_.create(labels_spectrum_.size(), labels_spectrum_.type());
    const cv::Vec2f* g = labels_spectrum_.ptr<cv::Vec2f>();
    cv::Vec2f* out = shifted_labels_.ptr<cv::Vec2f>();
    for (int k = 0; k < labels_spectrum_.cols; ++k) {
      const double phase = -2.0 * CV_PI * k * shift / factors_.cols;
      const float c = float(std::cos(phase)), s = float(std::sin(phase));
      out[k] = {g[k][0] * c - g[k][1] * s, g[k][0] * s + g[k][1] * c};
    }
  }
  const cv::Mat& labels = shift != 0.0 ? shifted_labels_ : labels_spectrum_;
  // A = F . conj(G) per feature row, B = sum_l |F^l|^2, each interpolated with eta = learning_rate
  // (eq. 5a, 5b; the first frame takes them as they are); on the K non-negative frequencies.
  const cv::Mat denominator = summed_product(f, f);
  const bool first = numerator_.empty() || numerator_.size() != f.size();
  const float eta = first ? 1.0f : float(config_.learning_rate);
  if (first) numerator_.create(f.size(), CV_32FC2);
  const cv::Vec2f* g = labels.ptr<cv::Vec2f>();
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
