#include "struck_svm.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace superion::vision::detail {
namespace {

constexpr double kZeroBeta = 1e-8;  // a support vector with |beta| below this is removed

}  // namespace

double StruckSvm::kernel(const float* a, const float* b, int d) const {
  double squared = 0.0;
  for (int k = 0; k < d; ++k) {
    const double diff = double(a[k]) - double(b[k]);
    squared += diff * diff;
  }
  return std::exp(-params_.kernel_sigma * squared);
}

cv::Mat StruckSvm::scores(const cv::Mat& features) const {
  cv::Mat out = cv::Mat::zeros(features.rows, 1, CV_64F);
  if (svs_.empty()) return out;
  const int d = features.cols;
  cv::Mat sv_matrix(int(svs_.size()), d, CV_32F);
  for (std::size_t j = 0; j < svs_.size(); ++j) std::copy_n(sv_features(svs_[j]), d, sv_matrix.ptr<float>(int(j)));
  cv::Mat squared;  // n x m squared distances |x - s_j|^2 (OpenCV's vectorised batch distance)
  cv::batchDistance(features, sv_matrix, squared, CV_32F, cv::noArray(), cv::NORM_L2SQR);
  cv::Mat k;
  cv::exp(squared * -params_.kernel_sigma, k);
  cv::Mat beta(int(svs_.size()), 1, CV_32F);
  for (std::size_t j = 0; j < svs_.size(); ++j) beta.at<float>(int(j)) = float(svs_[j].beta);
  cv::Mat f = k * beta;  // F(x, y) = sum_j beta_j k(x, s_j)
  f.convertTo(out, CV_64F);
  return out;
}

std::vector<double> StruckSvm::gradients(int pattern) const {
  const Pattern& p = patterns_[std::size_t(pattern)];
  const cv::Mat f = scores(p.features);
  std::vector<double> g(p.losses.size());
  for (std::size_t y = 0; y < g.size(); ++y) g[y] = -p.losses[y] - f.at<double>(int(y));
  return g;
}

int StruckSvm::add_support_vector(int pattern, int sample, double gradient) {
  for (std::size_t j = 0; j < svs_.size(); ++j) {
    if (svs_[j].pattern == pattern && svs_[j].sample == sample) return int(j);
  }
  svs_.push_back({pattern, sample, 0.0, gradient});
  ++patterns_[std::size_t(pattern)].sv_count;
  const int d = patterns_[std::size_t(pattern)].features.cols;
  const float* x = sv_features(svs_.back());
  std::vector<double> row(svs_.size());
  for (std::size_t j = 0; j < svs_.size(); ++j) row[j] = kernel(x, sv_features(svs_[j]), d);
  for (std::size_t j = 0; j + 1 < svs_.size(); ++j) gram_[j].push_back(row[j]);
  gram_.push_back(std::move(row));
  return int(svs_.size()) - 1;
}

void StruckSvm::remove_support_vector(int index) {
  --patterns_[std::size_t(svs_[std::size_t(index)].pattern)].sv_count;
  svs_.erase(svs_.begin() + index);
  gram_.erase(gram_.begin() + index);
  for (std::vector<double>& row : gram_) row.erase(row.begin() + index);
}

// SMO step on the pair (plus, minus) of one pattern (sec. 4.1): the largest increase of the dual
// along beta_plus += lambda, beta_minus -= lambda, with beta_plus <= C delta(y+, y_i) (eq. 17).
void StruckSvm::smo_step(int plus, int minus) {
  if (plus == minus) return;
  SupportVector& p = svs_[std::size_t(plus)];
  SupportVector& m = svs_[std::size_t(minus)];
  const double curvature = gram_[plus][plus] + gram_[minus][minus] - 2.0 * gram_[plus][minus];
  if (curvature <= 0.0) return;
  const double bound = (is_positive(p) ? params_.c : 0.0) - p.beta;
  const double lambda = std::clamp((p.gradient - m.gradient) / curvature, 0.0, bound);
  p.beta += lambda;
  m.beta -= lambda;
  for (std::size_t j = 0; j < svs_.size(); ++j) svs_[j].gradient -= lambda * (gram_[j][plus] - gram_[j][minus]);
  // Remove the support vectors whose coefficient vanished (larger index first).
  for (int k : {std::max(plus, minus), std::min(plus, minus)}) {
    if (std::abs(svs_[std::size_t(k)].beta) < kZeroBeta) remove_support_vector(k);
  }
}

// ProcessNew: y+ = y_i, y- = argmin_y g_i(y) over all samples of the new pattern.
void StruckSvm::process_new(int pattern) {
  const std::vector<double> g = gradients(pattern);
  const int worst = int(std::min_element(g.begin() + 1, g.end()) - g.begin());
  const int plus = add_support_vector(pattern, 0, g[0]);
  const int minus = add_support_vector(pattern, worst, g[std::size_t(worst)]);
  smo_step(plus, minus);
}

// ProcessOld: a random old pattern; y+ = argmax g over its support vectors that may still grow,
// y- = argmin g over all its samples (which may add a support vector).
void StruckSvm::process_old() {
  if (patterns_.empty()) return;
  const int pattern = std::uniform_int_distribution<int>(0, int(patterns_.size()) - 1)(rng_);
  int plus = -1;
  for (std::size_t j = 0; j < svs_.size(); ++j) {
    const SupportVector& sv = svs_[j];
    if (sv.pattern != pattern || sv.beta >= (is_positive(sv) ? params_.c : 0.0)) continue;
    if (plus < 0 || sv.gradient > svs_[std::size_t(plus)].gradient) plus = int(j);
  }
  if (plus < 0) return;
  const std::vector<double> g = gradients(pattern);
  const int worst = int(std::min_element(g.begin(), g.end()) - g.begin());
  const int minus = add_support_vector(pattern, worst, g[std::size_t(worst)]);
  smo_step(plus, minus);
}

// Optimize: a random old pattern; y+ and y- both among its support vectors.
void StruckSvm::optimize() {
  if (patterns_.empty()) return;
  const int pattern = std::uniform_int_distribution<int>(0, int(patterns_.size()) - 1)(rng_);
  int plus = -1, minus = -1;
  for (std::size_t j = 0; j < svs_.size(); ++j) {
    const SupportVector& sv = svs_[j];
    if (sv.pattern != pattern) continue;
    if (sv.beta < (is_positive(sv) ? params_.c : 0.0) && (plus < 0 || sv.gradient > svs_[std::size_t(plus)].gradient)) {
      plus = int(j);
    }
    if (minus < 0 || sv.gradient < svs_[std::size_t(minus)].gradient) minus = int(j);
  }
  if (plus >= 0 && minus >= 0) smo_step(plus, minus);
}

// Budget maintenance (sec. 5): remove the negative support vector whose removal changes w the
// least, |dw|^2 = beta_r^2 (k_rr + k_pp - 2 k_rp), moving its coefficient to the positive support
// vector p of its pattern so that the pattern's betas still sum to zero.
void StruckSvm::enforce_budget() {
  while (int(svs_.size()) > params_.budget) {
    int best = -1, best_positive = -1;
    double best_change = std::numeric_limits<double>::infinity();
    for (std::size_t r = 0; r < svs_.size(); ++r) {
      if (svs_[r].beta >= 0.0) continue;
      int positive = -1;
      for (std::size_t p = 0; p < svs_.size(); ++p) {
        if (svs_[p].pattern == svs_[r].pattern && is_positive(svs_[p])) positive = int(p);
      }
      if (positive < 0) continue;
      const double change = svs_[r].beta * svs_[r].beta * (gram_[r][r] + gram_[positive][positive] - 2.0 * gram_[r][positive]);
      if (change < best_change) {
        best_change = change;
        best = int(r);
        best_positive = positive;
      }
    }
    if (best < 0) return;
    const double beta = svs_[std::size_t(best)].beta;
    // F changes by beta (k(., p) - k(., r)), so g = -Delta - F changes by the opposite.
    for (std::size_t j = 0; j < svs_.size(); ++j) svs_[j].gradient -= beta * (gram_[j][best_positive] - gram_[j][best]);
    svs_[std::size_t(best_positive)].beta += beta;
    const bool positive_vanishes = std::abs(svs_[std::size_t(best_positive)].beta) < kZeroBeta;
    remove_support_vector(best);
    if (positive_vanishes) remove_support_vector(best_positive > best ? best_positive - 1 : best_positive);
  }
}

void StruckSvm::drop_empty_patterns() {
  for (int i = int(patterns_.size()) - 1; i >= 0; --i) {
    if (patterns_[std::size_t(i)].sv_count > 0) continue;
    patterns_.erase(patterns_.begin() + i);
    for (SupportVector& sv : svs_) {
      if (sv.pattern > i) --sv.pattern;
    }
  }
}

void StruckSvm::learn(const cv::Mat& features, const std::vector<double>& losses) {
  CV_Assert(features.type() == CV_32F && features.rows == int(losses.size()) && features.rows >= 2);
  patterns_.push_back({features.clone(), losses, 0});
  process_new(int(patterns_.size()) - 1);
  enforce_budget();
  for (int r = 0; r < params_.process_old_steps; ++r) {
    process_old();
    enforce_budget();
    for (int o = 0; o < params_.optimize_steps; ++o) optimize();
  }
  drop_empty_patterns();
}

void StruckSvm::reset() {
  patterns_.clear();
  svs_.clear();
  gram_.clear();
  rng_.seed(7);
}

}  // namespace superion::vision::detail
