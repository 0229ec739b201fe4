#include "scale_filter.h"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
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
  const int S = config_.number_of_scales;
  base_size_ = target_size;
  // Fixed model area (the target's aspect), in whole fHOG cells (so that no pixel row or column
  // of the sample is left out of the features, which would shift it), at least one a side.
  const double f = std::sqrt(config_.model_area_px / (target_size.area()));
  model_size_ = {kScaleCellPx * std::max(1, int(std::lround(target_size.width * f / kScaleCellPx))),
                 kScaleCellPx * std::max(1, int(std::lround(target_size.height * f / kScaleCellPx)))};

  factors_.create(1, S, CV_64F);
  cv::Mat labels(1, S, CV_32F);
  const double sigma = config_.sigma_factor * std::sqrt(double(S));  // in scale steps
  for (int i = 0; i < S; ++i) {
    const double n = double(i) - 0.5 * (S - 1);
    factors_.at<double>(i) = std::pow(config_.scale_step, n);
    labels.at<float>(i) = float(std::exp(-0.5 * n * n / (sigma * sigma)));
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

const cv::Mat& ScaleFilter::sample_spectra(const cv::Mat& frame, const cv::Point2d& centre, double scale) {
  const int S = config_.number_of_scales;
  const double largest = factors_.at<double>(S - 1);
  // Resample the largest window once to about model size x largest factor (area averaging), then
  // resample every scale's window out of it to the model size with an exact, sub-pixel affine map:
  // one expensive resize instead of S, and no rounding of the window sizes (2 % of a small model
  // is a fraction of a pixel).
  const cv::Size big_size{int(std::ceil(model_size_.width * largest)), int(std::ceil(model_size_.height * largest))};
  const ImageWindow big =
      sample_window(frame, centre, {base_size_.width * scale * largest, base_size_.height * scale * largest}, big_size);
  // Grey for fHOG; with a colour frame also CIE Lab for three colour channels per cell, as in the
  // translation filter.
  cv::Mat big_gray = big.pixels, big_lab;
  const bool color = big.pixels.channels() == 3;
  if (color) {
    cv::cvtColor(big.pixels, big_gray, cv::COLOR_BGR2GRAY);
    cv::cvtColor(big.pixels, big_lab, cv::COLOR_BGR2Lab);
  }
  // Frame px per big px, per axis, and the big image's pixel of the (unrounded) centre.
  const double ratio_x = big.size.width / big_gray.cols, ratio_y = big.size.height / big_gray.rows;
  const double cx = 0.5 * (big_gray.cols - 1) + (centre.x - big.centre.x) / ratio_x;
  const double cy = 0.5 * (big_gray.rows - 1) + (centre.y - big.centre.y) / ratio_y;

  cv::Mat& sample = sample_;
  cv::Mat& lab_cells = lab_cells_;
  std::vector<cv::Mat>& planes = planes_;
  std::vector<cv::Mat>& lab_planes = lab_planes_;
  cv::Mat& features = features_;
  for (int i = 0; i < S; ++i) {
    const double a = factors_.at<double>(i);
    // Model pixel u maps to big pixel cx + (u - (W - 1) / 2) * f: the window of base x scale x a
    // frame px spread over the model's W pixels.
    const double fx = base_size_.width * scale * a / ratio_x / model_size_.width;
    const double fy = base_size_.height * scale * a / ratio_y / model_size_.height;
    const cv::Matx23d model_to_big{fx, 0.0, cx - fx * 0.5 * (model_size_.width - 1),
                                   0.0, fy, cy - fy * 0.5 * (model_size_.height - 1)};
    cv::warpAffine(big_gray, sample, model_to_big, model_size_, cv::INTER_LINEAR | cv::WARP_INVERSE_MAP,
                   cv::BORDER_REPLICATE);
    compute_fhog(sample, kScaleCellPx, planes);
    if (color) {
      cv::warpAffine(big_lab, sample, model_to_big, model_size_, cv::INTER_LINEAR | cv::WARP_INVERSE_MAP,
                     cv::BORDER_REPLICATE);
      cv::resize(sample, lab_cells, planes[0].size(), 0, 0, cv::INTER_AREA);
      lab_cells.convertTo(lab_cells, CV_32F, 1.0 / 255.0, -0.5);
      cv::split(lab_cells, lab_planes);
      planes.insert(planes.end(), lab_planes.begin(), lab_planes.end());
    }
    const int per_plane = int(planes[0].total());
    const int channels = int(planes.size());
    if (i == 0) features.create(per_plane * channels, S, CV_32F);  // reallocates only on a new size
    const float weight = window_.at<float>(i);
    for (int c = 0; c < channels; ++c) {
      const float* p = planes[c].ptr<float>();
      for (int k = 0; k < per_plane; ++k) features.at<float>(c * per_plane + k, i) = weight * p[k];
    }
  }
  cv::dft(features, spectra_, cv::DFT_COMPLEX_OUTPUT | cv::DFT_ROWS);
  return spectra_;
}

double ScaleFilter::estimate(const cv::Mat& frame, const cv::Point2d& centre, double scale) {
  if (numerator_.empty() || config_.number_of_scales < 2) return scale;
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
  cv::Mat response;
  cv::idft(response_spectrum, response, cv::DFT_SCALE | cv::DFT_REAL_OUTPUT | cv::DFT_ROWS);
  cv::Point best;
  cv::minMaxLoc(response, nullptr, nullptr, nullptr, &best);
  return std::clamp(scale * factors_.at<double>(best.x), min_scale_, max_scale_);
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
