#include "superion/vision/correlation.h"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>

namespace superion::vision {
namespace {

// Shift index i of an n-periodic signal to (-n/2, n/2].
int wrapped(int i, int n) { return i > n / 2 ? i - n : i; }

// Vertex of the parabola through (-1, left), (0, centre), (1, right), clamped to half a cell.
double parabola_offset(double left, double centre, double right) {
  const double curvature = left - 2.0 * centre + right;
  if (!(curvature < 0.0)) return 0.0;  // not a maximum (flat or NaN): no refinement
  return std::clamp(0.5 * (left - right) / curvature, -0.5, 0.5);
}

}  // namespace

FeatureSpectra to_spectra(const std::vector<cv::Mat>& planes, const cv::Mat& window) {
  FeatureSpectra out;
  out.channels.resize(planes.size());
  cv::Mat weighted;
  for (std::size_t c = 0; c < planes.size(); ++c) {
    const cv::Mat* plane = &planes[c];
    if (!window.empty()) {
      cv::multiply(planes[c], window, weighted);
      plane = &weighted;
    }
    out.squared_norm += plane->dot(*plane);
    out.elements += double(plane->total());
    cv::dft(*plane, out.channels[c]);  // CCS-packed: real input, half the work of a full spectrum
  }
  return out;
}

void interpolate(FeatureSpectra& model, const FeatureSpectra& sample, double rate) {
  CV_Assert(model.channels.size() == sample.channels.size());
  for (std::size_t c = 0; c < model.channels.size(); ++c) {
    cv::addWeighted(model.channels[c], 1.0 - rate, sample.channels[c], rate, 0.0, model.channels[c]);
  }
  // The norm is that of the interpolated map (not the interpolated norms, which overestimate it):
  // |x|^2 = c(0) of its auto-correlation c = F^-1(sum_ch |x^|^2).
  model.squared_norm = double(cross_correlation(model, model).at<float>(0, 0));
}

cv::Mat cross_correlation(const FeatureSpectra& x, const FeatureSpectra& z) {
  CV_Assert(!x.channels.empty() && x.channels.size() == z.channels.size());
  // Sum over channels of the cross-power spectra (eq. 31's sum of F(x_c)* . F(z_c)).
  cv::Mat cross = cv::Mat::zeros(x.channels[0].size(), x.channels[0].type()), product;
  for (std::size_t c = 0; c < x.channels.size(); ++c) {
    cv::mulSpectrums(z.channels[c], x.channels[c], product, 0, /*conjB=*/true);
    cross += product;
  }
  cv::Mat correlation;  // c(d) = sum_p x(p) z(p + d)
  cv::idft(cross, correlation, cv::DFT_SCALE | cv::DFT_REAL_OUTPUT);
  return correlation;
}

cv::Mat gaussian_correlation(const FeatureSpectra& x, const FeatureSpectra& z, double sigma) {
  const cv::Mat correlation = cross_correlation(x, z);
  // |x - z(. + d)|^2 = |x|^2 + |z|^2 - 2 c(d); the model's |x|^2 is interpolated like its spectrum,
  // so clamp the rounding below zero.
  cv::Mat distance = (x.squared_norm + z.squared_norm) - 2.0 * correlation;
  cv::max(distance, 0.0, distance);
  cv::Mat k;
  cv::exp(distance * (-1.0 / (sigma * sigma * x.elements)), k);
  return k;
}

cv::Mat cosine_window(const cv::Size& size) {
  cv::Mat window;
  cv::createHanningWindow(window, size, CV_32F);
  // OpenCV's window is zero on the first row and column and symmetric; for sizes < 3 it is all
  // zero, so use a flat window there.
  if (size.width < 3 || size.height < 3) window = cv::Mat::ones(size, CV_32F);
  return window;
}

cv::Mat gaussian_labels(const cv::Size& size, double sigma) {
  cv::Mat labels(size, CV_32F);
  const double scale = -0.5 / (sigma * sigma);
  for (int r = 0; r < size.height; ++r) {
    const int dy = wrapped(r, size.height);
    for (int c = 0; c < size.width; ++c) {
      const int dx = wrapped(c, size.width);
      labels.at<float>(r, c) = float(std::exp(scale * double(dx * dx + dy * dy)));
    }
  }
  return labels;
}

double peak_to_sidelobe_ratio(const cv::Mat& response, cv::Point at, int exclusion_radius) {
  CV_Assert(response.type() == CV_32F && !response.empty());
  const int rows = response.rows, cols = response.cols;
  // Sidelobe statistics over the elements outside the (cyclic) exclusion square.
  double sum = 0.0, sum_sq = 0.0;
  std::size_t count = 0;
  for (int r = 0; r < rows; ++r) {
    const bool near_row = std::abs(wrapped((r - at.y + rows) % rows, rows)) <= exclusion_radius;
    const float* row = response.ptr<float>(r);
    for (int c = 0; c < cols; ++c) {
      if (near_row && std::abs(wrapped((c - at.x + cols) % cols, cols)) <= exclusion_radius) continue;
      sum += row[c];
      sum_sq += double(row[c]) * row[c];
      ++count;
    }
  }
  if (count < 2) return 0.0;
  const double mean = sum / double(count);
  const double variance = std::max(0.0, sum_sq / double(count) - mean * mean);
  return (double(response.at<float>(at)) - mean) / std::sqrt(variance + 1e-12);
}

ResponsePeak find_peak(const cv::Mat& response, int exclusion_radius) {
  CV_Assert(response.type() == CV_32F && !response.empty());
  const int rows = response.rows, cols = response.cols;
  double max_value = 0.0;
  cv::Point at;
  cv::minMaxLoc(response, nullptr, &max_value, nullptr, &at);
  auto value = [&](int r, int c) { return double(response.at<float>((r + rows) % rows, (c + cols) % cols)); };

  ResponsePeak peak;
  peak.value = max_value;
  peak.shift.x = wrapped(at.x, cols) +
                 (cols >= 3 ? parabola_offset(value(at.y, at.x - 1), max_value, value(at.y, at.x + 1)) : 0.0);
  peak.shift.y = wrapped(at.y, rows) +
                 (rows >= 3 ? parabola_offset(value(at.y - 1, at.x), max_value, value(at.y + 1, at.x)) : 0.0);

  peak.psr = peak_to_sidelobe_ratio(response, at, exclusion_radius);
  return peak;
}

}  // namespace superion::vision
