// The Fourier-domain machinery of our KCF: the Gaussian kernel correlation computed with DFTs
// equals the direct computation over every cyclic shift; labels, window and peak refinement.
#include "superion/vision/correlation.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "synthetic_scene.h"

namespace superion::vision {
namespace {

using testing::random_planes;

// k(d) = exp(-|x - z(. + d)|^2 / (sigma^2 N)) by summing over every cell of every channel, for every
// cyclic shift d: the O(N^2) definition eq. 31 computes in O(N log N).
cv::Mat direct_gaussian_correlation(const std::vector<cv::Mat>& x, const std::vector<cv::Mat>& z, double sigma) {
  const int rows = x[0].rows, cols = x[0].cols;
  const double n = double(rows) * cols * double(x.size());
  cv::Mat k(rows, cols, CV_32F);
  for (int dy = 0; dy < rows; ++dy) {
    for (int dx = 0; dx < cols; ++dx) {
      double squared = 0.0;
      for (std::size_t c = 0; c < x.size(); ++c) {
        for (int r = 0; r < rows; ++r) {
          for (int q = 0; q < cols; ++q) {
            const double diff = x[c].at<float>(r, q) - z[c].at<float>((r + dy) % rows, (q + dx) % cols);
            squared += diff * diff;
          }
        }
      }
      k.at<float>(dy, dx) = float(std::exp(-squared / (sigma * sigma * n)));
    }
  }
  return k;
}

TEST(Correlation, FourierKernelCorrelationEqualsTheDirectOneOverAllCyclicShifts) {
  for (const cv::Size size : {cv::Size{6, 5}, cv::Size{8, 8}, cv::Size{7, 4}}) {
    const std::vector<cv::Mat> x = random_planes(size, 3, 1), z = random_planes(size, 3, 2);
    for (double sigma : {0.5, 2.0}) {
      const cv::Mat fourier = gaussian_correlation(to_spectra(x), to_spectra(z), sigma);
      const cv::Mat direct = direct_gaussian_correlation(x, z, sigma);
      ASSERT_EQ(fourier.size(), direct.size());
      EXPECT_LT(cv::norm(fourier, direct, cv::NORM_INF), 1e-5) << size << " sigma " << sigma;
    }
  }
}

TEST(Correlation, AutoCorrelationPeaksAtZeroShiftAndAShiftedCopyAtItsShift) {
  const cv::Size size{16, 12};
  const std::vector<cv::Mat> x = random_planes(size, 2, 3);
  std::vector<cv::Mat> z;  // x moved by (+3, +2): z(p) = x(p - d), so k peaks at d
  for (const cv::Mat& p : x) {
    cv::Mat moved(p.size(), p.type());
    for (int r = 0; r < p.rows; ++r) {
      for (int c = 0; c < p.cols; ++c) moved.at<float>((r + 2) % p.rows, (c + 3) % p.cols) = p.at<float>(r, c);
    }
    z.push_back(moved);
  }
  const cv::Mat self = gaussian_correlation(to_spectra(x), to_spectra(x), 0.5);
  EXPECT_NEAR(self.at<float>(0, 0), 1.0, 1e-5);
  const ResponsePeak peak = find_peak(gaussian_correlation(to_spectra(x), to_spectra(z), 0.5), 1);
  EXPECT_NEAR(peak.shift.x, 3.0, 0.5);
  EXPECT_NEAR(peak.shift.y, 2.0, 0.5);
}

TEST(Correlation, LabelsPeakAtTheOriginAndWrap) {
  const cv::Mat y = gaussian_labels({10, 8}, 1.5);
  EXPECT_FLOAT_EQ(y.at<float>(0, 0), 1.0f);
  EXPECT_FLOAT_EQ(y.at<float>(0, 1), y.at<float>(0, 9));  // shift +1 and -1 alike
  EXPECT_FLOAT_EQ(y.at<float>(1, 0), y.at<float>(7, 0));
  EXPECT_NEAR(y.at<float>(0, 1), std::exp(-0.5 / (1.5 * 1.5)), 1e-6);
}

TEST(Correlation, PeakIsRefinedBelowACellAndThePsrSeparatesPeakFromNoise) {
  // A Gaussian bump centred at the cyclic shift (-2.3, 1.4) on a weak random floor.
  const cv::Size size{24, 20};
  cv::Mat response(size, CV_32F);
  cv::RNG rng(4);
  for (int r = 0; r < size.height; ++r) {
    for (int c = 0; c < size.width; ++c) {
      const double dx = (c > size.width / 2 ? c - size.width : c) + 2.3;
      const double dy = (r > size.height / 2 ? r - size.height : r) - 1.4;
      response.at<float>(r, c) = float(std::exp(-0.5 * (dx * dx + dy * dy) / 2.0) + rng.uniform(0.0, 0.05));
    }
  }
  const ResponsePeak peak = find_peak(response, 3);
  EXPECT_NEAR(peak.shift.x, -2.3, 0.15);
  EXPECT_NEAR(peak.shift.y, 1.4, 0.15);
  EXPECT_GT(peak.psr, 20.0);
  // Noise alone: no peak stands out.
  cv::Mat noise(size, CV_32F);
  rng.fill(noise, cv::RNG::UNIFORM, 0.0, 1.0);
  EXPECT_LT(find_peak(noise, 3).psr, 4.0);
}

TEST(Correlation, CosineWindowIsZeroAtTheEdgeAndOneInTheMiddle) {
  const cv::Mat w = cosine_window({9, 9});
  EXPECT_NEAR(w.at<float>(0, 0), 0.0f, 1e-6);
  EXPECT_NEAR(w.at<float>(4, 4), 1.0f, 1e-6);
  EXPECT_EQ(cv::countNonZero(cosine_window({2, 2})), 4);  // degenerate sizes: flat, not zero
}

}  // namespace
}  // namespace superion::vision
