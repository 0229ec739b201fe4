#pragma once
// The Fourier-domain machinery of kernelized correlation filters (Henriques, Caseiro, Martins,
// Batista, "High-Speed Tracking with Kernelized Correlation Filters", TPAMI 2015): multi-channel
// spectra, the Gaussian kernel correlation of eq. 31 over all cyclic shifts at once, the cosine
// window, the Gaussian regression target, sub-cell peak refinement and the peak-to-sidelobe ratio.
#include <opencv2/core.hpp>

#include <vector>

namespace superion::vision {

// The DFT (CV_32F, CCS-packed as cv::dft makes it for real input) of every channel of a feature map, with the squared norm of
// the map in the spatial domain and its element count (cells x channels), as eq. 31 needs them.
struct FeatureSpectra {
  std::vector<cv::Mat> channels;
  double squared_norm = 0.0;
  double elements = 0.0;
};

// `planes` (CV_32F, one size) times `window` (same size, or empty for none), transformed.
FeatureSpectra to_spectra(const std::vector<cv::Mat>& planes, const cv::Mat& window = {});

// Element-wise (1 - rate) * model + rate * sample, the linear interpolation of sec. 5.4.
void interpolate(FeatureSpectra& model, const FeatureSpectra& sample, double rate);

// Cross-correlation over all cyclic shifts, c(d) = sum_ch sum_p x(p) z(p + d), CV_32F.
cv::Mat cross_correlation(const FeatureSpectra& x, const FeatureSpectra& z);

// Gaussian kernel correlation k^{xz} (eq. 31) in the spatial domain, CV_32F of the map's size:
//   k(d) = exp(-max(0, |x|^2 + |z|^2 - 2 c(d)) / (sigma^2 N)),  c = F^-1(sum_ch conj(x^) . z^),
// i.e. element d is the kernel between x and z cyclically shifted by d, z(p + d), for every d.
// N = x.elements (the reference implementation's normalisation by numel). Spectra of one size.
cv::Mat gaussian_correlation(const FeatureSpectra& x, const FeatureSpectra& z, double sigma);

// Hann window (the "cosine window" of sec. 6.2), CV_32F of `size`.
cv::Mat cosine_window(const cv::Size& size);

// The regression target y (sec. 5.1): a Gaussian of std `sigma` (cells) peaking at element (0, 0)
// and wrapped cyclically, so that the response of an unmoved target peaks at zero shift.
cv::Mat gaussian_labels(const cv::Size& size, double sigma);

struct ResponsePeak {
  cv::Point2d shift;  // cyclic shift of the maximum, in cells, in (-size/2, size/2], sub-cell
  double value = 0.0;  // the maximum response
  double psr = 0.0;    // peak-to-sidelobe ratio: (peak - mean) / std of the response outside the peak
};

// The maximum of a CV_32F response with parabolic sub-cell refinement along each axis (on the
// cyclic neighbours), and its PSR (Bolme et al., CVPR 2010) with the sidelobe = every element
// farther than `exclusion_radius` cells (cyclically) from the maximum.
ResponsePeak find_peak(const cv::Mat& response, int exclusion_radius);

// The PSR of a CV_32F response at the element `at` (not necessarily its maximum: KCF with the colour
// model reads the correlation response at the merged response's peak), with the same sidelobe.
double peak_to_sidelobe_ratio(const cv::Mat& response, cv::Point at, int exclusion_radius);

}  // namespace superion::vision
