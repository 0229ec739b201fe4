#pragma once
// Felzenszwalb HOG ("fHOG", Felzenszwalb, Girshick, McAllester, Ramanan, PAMI 2010, sec. 6):
// 31 features per cell of cell_size x cell_size pixels — 18 contrast-sensitive orientations,
// 9 contrast-insensitive ones and 4 gradient energies, each normalised by the four 2x2-cell blocks
// around the cell and truncated at 0.2. The features of our KCF (kcf.h), its scale filter and
// usable by any tracker.
#include <opencv2/core.hpp>

#include <vector>

namespace superion::vision {

inline constexpr int kFhogChannels = 31;

// The fHOG of `image` (8-bit or float, one channel) as kFhogChannels CV_32F planes of
// floor(rows / cell_size_px) x floor(cols / cell_size_px) cells (pixels beyond the last whole cell
// are ignored). Each pixel votes with its gradient magnitude into the two nearest orientation bins
// and the four nearest cells (bilinear), as in the paper. `planes` is reused when it has the size.
// Throws cv::Exception for an unsupported image or an image smaller than one cell.
void compute_fhog(const cv::Mat& image, int cell_size_px, std::vector<cv::Mat>& planes);

}  // namespace superion::vision
