#include "background_aware_filter.h"

#include <algorithm>
#include <complex>

namespace superion::vision::detail {

using Complex = std::complex<float>;

void BackgroundAwareFilter::init(const cv::Mat& labels, const cv::Rect& support) {
  CV_Assert(labels.type() == CV_32F && !support.empty() && (support & cv::Rect({}, labels.size())) == support);
  support_ = support;
  cv::dft(labels, labels_spectrum_, cv::DFT_COMPLEX_OUTPUT);
  model_.clear();
  g_.clear();
}

void BackgroundAwareFilter::transform(const std::vector<cv::Mat>& planes, const cv::Mat& window,
                                      std::vector<cv::Mat>& spectra) {
  spectra.resize(planes.size());
  cv::Mat weighted;
  for (std::size_t c = 0; c < planes.size(); ++c) {
    cv::multiply(planes[c], window, weighted);
    cv::dft(weighted, spectra[c], cv::DFT_COMPLEX_OUTPUT);
  }
}

void BackgroundAwareFilter::learn(const std::vector<cv::Mat>& spectra, double rate) {
  CV_Assert(!spectra.empty() && spectra[0].size() == labels_spectrum_.size());
  if (model_.size() != spectra.size()) {
    model_.resize(spectra.size());
    for (std::size_t c = 0; c < spectra.size(); ++c) spectra[c].copyTo(model_[c]);
  } else {
    for (std::size_t c = 0; c < spectra.size(); ++c) cv::addWeighted(model_[c], 1.0 - rate, spectra[c], rate, 0.0, model_[c]);
  }
  solve();
}

// ADMM (the paper's sec. 3) on
//   E(g, h) = 1/2 |y - sum_c x_c * g_c|^2 + lambda/2 |h|^2   subject to g = h, h = 0 outside the support,
// with x * g the correlation over every cyclic shift. Per Fourier frequency t the g step is the
// K x K system (x x^H + mu I) g = x conj(y) - zeta + mu h (K channels; x, g, h, zeta the
// frequency-t values), solved in O(K) by Sherman-Morrison:
//   g = (q - x (x^H q) / (mu + x^H x)) / mu,  q = x conj(y) - zeta + mu h.
// The h step is element-wise in the spatial domain, h = (mu g + zeta) / (lambda + mu), then set to
// zero outside the support; then zeta += mu (g - h) and mu grows by `penalty_growth`. mu is
// scaled by the window's cell count N, the unnormalised DFT's energy scale, so that `penalty` does
// not depend on the window size. Each learn starts from g = h = zeta = 0 (the paper's code); the
// last g is the filter.
void BackgroundAwareFilter::solve() {
  const std::size_t channels = model_.size();
  const cv::Size size = model_[0].size();
  const double cells = double(size.area());
  g_.resize(channels);
  h_.resize(channels);
  zeta_.resize(channels);
  for (std::size_t c = 0; c < channels; ++c) g_[c].create(size, CV_32FC2);
  // The spectra are of real maps (Hermitian: X(r, c) = conj(X(-r, -c))), and so is the solution:
  // the g step solves the columns 0 .. W/2 and mirrors the rest. Complex values are (re, im)
  // float pairs, the loops run along a row per channel (vectorisable).
  const int half = size.width / 2 + 1;
  norms_.assign(std::size_t(size.height) * std::size_t(half), 0.0f);  // x^H x per frequency
  for (std::size_t c = 0; c < channels; ++c) {
    for (int r = 0; r < size.height; ++r) {
      const float* x = model_[c].ptr<float>(r);
      float* n = norms_.data() + std::size_t(r) * std::size_t(half);
      for (int i = 0; i < half; ++i) n[i] += x[2 * i] * x[2 * i] + x[2 * i + 1] * x[2 * i + 1];
    }
  }
  products_.resize(2 * std::size_t(half));
  double mu = config_.penalty * cells;
  const double mu_max = config_.max_penalty * cells;
  for (int iteration = 0; iteration < config_.iterations; ++iteration) {
    const bool first = iteration == 0;
    const float m = float(mu), inv_m = float(1.0 / mu);
    for (int r = 0; r < size.height; ++r) {
      const float* y = labels_spectrum_.ptr<float>(r);
      float* xq = products_.data();  // x^H q per column
      std::fill(products_.begin(), products_.end(), 0.0f);
      for (std::size_t c = 0; c < channels; ++c) {
        const float* x = model_[c].ptr<float>(r);
        float* g = g_[c].ptr<float>(r);
        const float* h = first ? nullptr : h_[c].ptr<float>(r);
        const float* z = first ? nullptr : zeta_[c].ptr<float>(r);
        for (int i = 0; i < half; ++i) {
          const float xr = x[2 * i], xi = x[2 * i + 1], yr = y[2 * i], yi = y[2 * i + 1];
          float qr = xr * yr + xi * yi, qi = xi * yr - xr * yi;  // x conj(y)
          if (!first) {  // h = zeta = 0 at first
            qr += m * h[2 * i] - z[2 * i];
            qi += m * h[2 * i + 1] - z[2 * i + 1];
          }
          g[2 * i] = qr;
          g[2 * i + 1] = qi;
          xq[2 * i] += xr * qr + xi * qi;  // conj(x) q
          xq[2 * i + 1] += xr * qi - xi * qr;
        }
      }
      const float* n = norms_.data() + std::size_t(r) * std::size_t(half);
      for (int i = 0; i < half; ++i) {
        const float d = 1.0f / (m + n[i]);
        xq[2 * i] *= d;
        xq[2 * i + 1] *= d;
      }
      for (std::size_t c = 0; c < channels; ++c) {  // g = (q - x k) / mu, k = x^H q / (mu + x^H x)
        const float* x = model_[c].ptr<float>(r);
        float* g = g_[c].ptr<float>(r);
        for (int i = 0; i < half; ++i) {
          const float xr = x[2 * i], xi = x[2 * i + 1], kr = xq[2 * i], ki = xq[2 * i + 1];
          g[2 * i] = (g[2 * i] - (xr * kr - xi * ki)) * inv_m;
          g[2 * i + 1] = (g[2 * i + 1] - (xr * ki + xi * kr)) * inv_m;
        }
      }
    }
    const int mirrored = size.width - size.width / 2 - 1;  // columns W/2 + 1 .. W - 1
    for (std::size_t c = 0; c < channels && mirrored > 0; ++c) {
      for (int r = 0; r < size.height; ++r) {
        Complex* row = g_[c].ptr<Complex>(r);
        const Complex* opposite = g_[c].ptr<Complex>((size.height - r) % size.height);
        for (int i = size.width / 2 + 1; i < size.width; ++i) row[i] = std::conj(opposite[size.width - i]);
      }
    }
    if (iteration + 1 == config_.iterations) break;  // the last h and zeta would not be used
    // h step. cut_ is zero outside the support from the first channel on: only the support's
    // block is ever written.
    const double to_h = 1.0 / (config_.lambda + mu);
    cut_ = cv::Mat::zeros(size, CV_32F);
    for (std::size_t c = 0; c < channels; ++c) {
      if (first) {
        cv::idft(g_[c], spatial_, cv::DFT_SCALE | cv::DFT_REAL_OUTPUT);  // zeta = 0
        spatial_(support_).convertTo(cut_(support_), CV_32F, mu * to_h);
      } else {
        cv::scaleAdd(g_[c], mu, zeta_[c], sum_);
        cv::idft(sum_, spatial_, cv::DFT_SCALE | cv::DFT_REAL_OUTPUT);
        spatial_(support_).convertTo(cut_(support_), CV_32F, to_h);
      }
      cv::dft(cut_, h_[c], cv::DFT_COMPLEX_OUTPUT);
      // zeta += mu (g - h)
      if (first) zeta_[c].create(size, CV_32FC2);
      const float m_f = float(mu);
      for (int r = 0; r < size.height; ++r) {
        const Complex* pg = g_[c].ptr<Complex>(r);
        const Complex* ph = h_[c].ptr<Complex>(r);
        Complex* pz = zeta_[c].ptr<Complex>(r);
        for (int i = 0; i < size.width; ++i) pz[i] = (first ? Complex{} : pz[i]) + m_f * (pg[i] - ph[i]);
      }
    }
    mu = std::min(mu * config_.penalty_growth, mu_max);
  }
}

cv::Mat BackgroundAwareFilter::response(const std::vector<cv::Mat>& spectra) const {
  CV_Assert(!g_.empty() && spectra.size() == g_.size());
  cv::Mat sum = cv::Mat::zeros(spectra[0].size(), CV_32FC2), product;
  for (std::size_t c = 0; c < spectra.size(); ++c) {
    cv::mulSpectrums(spectra[c], g_[c], product, 0, /*conjB=*/true);  // sum_c conj(g_c) . z_c
    sum += product;
  }
  cv::Mat out;
  cv::idft(sum, out, cv::DFT_SCALE | cv::DFT_REAL_OUTPUT);
  return out;
}

std::vector<cv::Mat> BackgroundAwareFilter::spatial_filter() const {
  std::vector<cv::Mat> out(g_.size());
  for (std::size_t c = 0; c < g_.size(); ++c) cv::idft(g_[c], out[c], cv::DFT_SCALE | cv::DFT_REAL_OUTPUT);
  return out;
}

}  // namespace superion::vision::detail
