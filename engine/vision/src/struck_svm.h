#pragma once
// The structured-output SVM of Struck (Hare, Golodetz, Saffari, Vineet, Cheng, Hicks, Torr,
// "Struck: Structured Output Tracking with Kernels", TPAMI 2016), learned online with LaRank
// (Bordes et al., ECML 2008): the score F(x, y) = sum_i beta_i k(x_i, y_i; x, y) over support
// vectors, trained by SMO steps between pairs of one support pattern (sec. 4, Algorithm 1),
// with a budget on the number of support vectors (sec. 5). Internal to Struck.
#include <opencv2/core.hpp>

#include <cstdint>
#include <random>
#include <vector>

namespace superion::vision::detail {

struct StruckSvmParams {
  double c = 100.0;            // slack weight C
  double kernel_sigma = 0.2;   // Gaussian kernel exp(-sigma |x - z|^2)
  int budget = 100;            // most support vectors kept
  int process_old_steps = 10;  // n_R: ProcessOld steps per frame
  int optimize_steps = 10;     // n_O: Optimize steps after each ProcessOld
};

class StruckSvm {
 public:
  explicit StruckSvm(const StruckSvmParams& params) : params_(params), rng_(7) {}

  // Scores F(x, y) of the rows of `features` (n x d, CV_32F).
  [[nodiscard]] cv::Mat scores(const cv::Mat& features) const;

  // One frame's learning (Algorithm 1): a new support pattern of samples `features` (n x d; row 0
  // is the true output y_i) with losses Delta(y, y_i) `losses` (n), then ProcessNew, and n_R
  // rounds of ProcessOld followed by n_O Optimize steps.
  void learn(const cv::Mat& features, const std::vector<double>& losses);

  void reset();
  [[nodiscard]] int support_vector_count() const { return int(svs_.size()); }

 private:
  struct Pattern {
    cv::Mat features;  // n x d
    std::vector<double> losses;
    int sv_count = 0;
  };
  struct SupportVector {
    int pattern;
    int sample;
    double beta = 0.0;
    double gradient = 0.0;  // g_i(y) = -Delta(y, y_i) - F(x_i, y)
  };

  [[nodiscard]] std::vector<double> gradients(int pattern) const;  // g for every sample of a pattern
  int add_support_vector(int pattern, int sample, double gradient);
  void remove_support_vector(int index);
  void smo_step(int plus, int minus);
  void process_new(int pattern);
  void process_old();
  void optimize();
  void enforce_budget();
  void drop_empty_patterns();
  [[nodiscard]] double kernel(const float* a, const float* b, int d) const;
  [[nodiscard]] const float* sv_features(const SupportVector& sv) const {
    return patterns_[std::size_t(sv.pattern)].features.ptr<float>(sv.sample);
  }
  [[nodiscard]] bool is_positive(const SupportVector& sv) const { return sv.sample == 0; }

  StruckSvmParams params_;
  std::vector<Pattern> patterns_;
  std::vector<SupportVector> svs_;
  std::vector<std::vector<double>> gram_;  // kernel between support vectors, symmetric
  std::mt19937 rng_;
};

}  // namespace superion::vision::detail
