#include "superion/vision/fhog.h"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>

namespace superion::vision {
namespace {

constexpr int kSensitiveBins = 18;    // over 360 degrees
constexpr int kInsensitiveBins = 9;   // over 180 degrees
constexpr float kTruncation = 0.2f;   // the paper's alpha
constexpr float kTextureWeight = 0.2357f;  // 1/sqrt(18): the energy features' scale (paper sec. 6.3)

// Gradient magnitude and orientation votes accumulated into 18-bin cell histograms (bilinear in
// space, linear in orientation). hist has cells_y x cells_x x 18 floats.
void cell_histograms(const cv::Mat& image, int cell, int cells_x, int cells_y, std::vector<float>& hist) {
  // Centred differences [-1 0 1] without smoothing (Dalal & Triggs found smoothing hurts), the
  // border replicated. One pass of our own instead of a conversion and two cv::Sobel calls, whose
  // set-up costs more than the work on the small patches of the scale filter; the same values
  // (differences of 8-bit or float pixels, one rounding each).
  thread_local cv::Mat dx, dy, magnitude, angle;
  dx.create(image.size(), CV_32F);
  dy.create(image.size(), CV_32F);
  const int w = image.cols, h = image.rows;
  auto differences = [&](auto pixel_type) {
    using P = decltype(pixel_type);
    for (int y = 0; y < h; ++y) {
      const P* row = image.ptr<P>(y);
      const P* up = image.ptr<P>(std::max(y - 1, 0));
      const P* down = image.ptr<P>(std::min(y + 1, h - 1));
      float* gx = dx.ptr<float>(y);
      float* gy = dy.ptr<float>(y);
      for (int x = 0; x < w; ++x) gy[x] = float(down[x]) - float(up[x]);
      // The interior without a clamp per pixel (a loop the compiler vectorises), then the two ends.
      for (int x = 1; x + 1 < w; ++x) gx[x] = float(row[x + 1]) - float(row[x - 1]);
      gx[0] = float(row[std::min(1, w - 1)]) - float(row[0]);
      if (w > 1) gx[w - 1] = float(row[w - 1]) - float(row[w - 2]);
    }
  };
  if (image.depth() == CV_8U) {
    differences(std::uint8_t{});
  } else {
    differences(float{});
  }
  cv::cartToPolar(dx, dy, magnitude, angle, false);  // angle in [0, 2 pi)

  // Votes go into a grid padded by one cell on every side, so that no vote needs a bounds check;
  // the padding is dropped at the end (votes there belong to no cell of the output).
  const int padded_x = cells_x + 2, padded_y = cells_y + 2;
  thread_local std::vector<float> padded;  // reused: no allocation per call
  padded.assign(static_cast<std::size_t>(padded_x * padded_y * kSensitiveBins), 0.0f);
  const float bins_per_radian = float(kSensitiveBins / (2.0 * CV_PI));
  const float inv_cell = 1.0f / float(cell);
  const int width = cells_x * cell, height = cells_y * cell;
  // Per column: the left cell (padded index) and the weight of the right one, the same for every row.
  thread_local std::vector<int> column_cell;
  thread_local std::vector<float> column_weight;
  column_cell.resize(static_cast<std::size_t>(width));
  column_weight.resize(static_cast<std::size_t>(width));
  for (int x = 0; x < width; ++x) {
    // Cell coordinate of the pixel centre: cell c covers [c*cell, (c+1)*cell), its centre at c + 0.5.
    const float cx = (float(x) + 0.5f) * inv_cell - 0.5f;
    const int x0 = int(std::floor(cx));
    column_cell[std::size_t(x)] = x0 + 1;
    column_weight[std::size_t(x)] = cx - float(x0);
  }
  for (int y = 0; y < height; ++y) {
    const float* mag_row = magnitude.ptr<float>(y);
    const float* ang_row = angle.ptr<float>(y);
    const float cy = (float(y) + 0.5f) * inv_cell - 0.5f;
    const int y0 = int(std::floor(cy));
    const float wy1 = cy - float(y0), wy0 = 1.0f - wy1;
    float* top = &padded[std::size_t(y0 + 1) * padded_x * kSensitiveBins];
    float* bottom = top + std::size_t(padded_x) * kSensitiveBins;
    for (int x = 0; x < width; ++x) {
      const float m = mag_row[x];
      if (m <= 0.0f) continue;
      const float o = ang_row[x] * bins_per_radian;
      int b0 = int(o);
      const float wb1 = o - float(b0), wb0 = 1.0f - wb1;
      if (b0 >= kSensitiveBins) b0 -= kSensitiveBins;  // o can round up to exactly 18
      const int b1 = b0 + 1 == kSensitiveBins ? 0 : b0 + 1;
      const float wx1 = column_weight[std::size_t(x)], wx0 = 1.0f - wx1;
      const std::size_t left = std::size_t(column_cell[std::size_t(x)]) * kSensitiveBins;
      const std::size_t right = left + kSensitiveBins;
      const float m0 = m * wb0, m1 = m * wb1;
      top[left + b0] += wy0 * wx0 * m0;
      top[left + b1] += wy0 * wx0 * m1;
      top[right + b0] += wy0 * wx1 * m0;
      top[right + b1] += wy0 * wx1 * m1;
      bottom[left + b0] += wy1 * wx0 * m0;
      bottom[left + b1] += wy1 * wx0 * m1;
      bottom[right + b0] += wy1 * wx1 * m0;
      bottom[right + b1] += wy1 * wx1 * m1;
    }
  }
  // Out bin by bin (bin-major: plane b is cells_y x cells_x), for the normalisation's loops over
  // the cells of a row.
  const std::size_t cells = std::size_t(cells_x) * cells_y;
  hist.resize(cells * kSensitiveBins);
  for (int b = 0; b < kSensitiveBins; ++b) {  // reading across the bins, writing along the rows
    for (int y = 0; y < cells_y; ++y) {
      const float* src = &padded[(std::size_t(y + 1) * padded_x + 1) * kSensitiveBins + std::size_t(b)];
      float* dst = &hist[std::size_t(b) * cells + std::size_t(y) * cells_x];
      for (int x = 0; x < cells_x; ++x) dst[x] = src[std::size_t(x) * kSensitiveBins];
    }
  }
}

float truncated(float v) { return v < kTruncation ? v : kTruncation; }

// One row of a contrast-sensitive feature: out = 0.5 sum_n min(h n_n, 0.2), the four truncated
// values added to the texture sums. norms and texture hold four rows of `cells` each. Separate
// functions with restrict pointers: told that nothing aliases, the compiler vectorises them.
void sensitive_row(const float* __restrict h, const float* __restrict norms, int cells, float* __restrict out,
                   float* __restrict texture) {
  const float* n0 = norms;
  const float* n1 = norms + cells;
  const float* n2 = norms + 2 * cells;
  const float* n3 = norms + 3 * cells;
  float* t0 = texture;
  float* t1 = texture + cells;
  float* t2 = texture + 2 * cells;
  float* t3 = texture + 3 * cells;
  for (int x = 0; x < cells; ++x) {
    const float v0 = truncated(h[x] * n0[x]), v1 = truncated(h[x] * n1[x]);
    const float v2 = truncated(h[x] * n2[x]), v3 = truncated(h[x] * n3[x]);
    out[x] = 0.5f * (((v0 + v1) + v2) + v3);
    t0[x] += v0;
    t1[x] += v1;
    t2[x] += v2;
    t3[x] += v3;
  }
}

// One row of a contrast-insensitive feature, from the two opposite sensitive bins h0 and h1.
void insensitive_row(const float* __restrict h0, const float* __restrict h1, const float* __restrict norms, int cells,
                     float* __restrict out) {
  const float* n0 = norms;
  const float* n1 = norms + cells;
  const float* n2 = norms + 2 * cells;
  const float* n3 = norms + 3 * cells;
  for (int x = 0; x < cells; ++x) {
    const float s = h0[x] + h1[x];
    out[x] = 0.5f * (((truncated(s * n0[x]) + truncated(s * n1[x])) + truncated(s * n2[x])) + truncated(s * n3[x]));
  }
}

}  // namespace

void compute_fhog(const cv::Mat& image, int cell_size_px, std::vector<cv::Mat>& planes) {
  CV_Assert(image.channels() == 1 && (image.depth() == CV_8U || image.depth() == CV_32F));
  CV_Assert(cell_size_px >= 1 && image.cols >= cell_size_px && image.rows >= cell_size_px);
  const int cells_x = image.cols / cell_size_px, cells_y = image.rows / cell_size_px;
  thread_local std::vector<float> hist;  // reused buffers: no allocation per call
  cell_histograms(image, cell_size_px, cells_x, cells_y, hist);

  // Energy of each cell: squared norm of its contrast-insensitive histogram (paper eq. 19's N),
  // into a grid padded by one cell whose edge repeats the grid's edge cells (they stand in for the
  // missing neighbours).
  const std::size_t cells = std::size_t(cells_x) * cells_y;
  const int ex = cells_x + 2;
  thread_local std::vector<float> energy;
  energy.assign(std::size_t(ex) * (cells_y + 2), 0.0f);
  for (int b = 0; b < kInsensitiveBins; ++b) {
    const float* h0 = &hist[std::size_t(b) * cells];
    const float* h1 = &hist[std::size_t(b + kInsensitiveBins) * cells];
    for (int y = 0; y < cells_y; ++y) {
      float* e = &energy[std::size_t(y + 1) * ex + 1];
      const std::size_t row = std::size_t(y) * cells_x;
      for (int x = 0; x < cells_x; ++x) {
        const float s = h0[row + x] + h1[row + x];
        e[x] += s * s;
      }
    }
  }
  for (int y = 1; y <= cells_y; ++y) {
    float* e = &energy[std::size_t(y) * ex];
    e[0] = e[1];
    e[ex - 1] = e[ex - 2];
  }
  std::copy_n(&energy[std::size_t(ex)], ex, energy.begin());
  std::copy_n(&energy[std::size_t(cells_y) * ex], ex, &energy[std::size_t(cells_y + 1) * ex]);

  planes.resize(kFhogChannels);
  for (cv::Mat& p : planes) p.create(cells_y, cells_x, CV_32F);
  constexpr float kEps = 1e-4f;
  // Row by row, each feature over the row's cells: loops of independent lanes, which the compiler
  // vectorises (a cell at a time, the truncations were branches and took half of the time).
  thread_local std::vector<float> norms, texture;
  norms.resize(4 * std::size_t(cells_x));
  texture.resize(4 * std::size_t(cells_x));
  for (int y = 0; y < cells_y; ++y) {
    // The four normalisation factors 1/N_{d,g}(i,j), d, g in {-1, +1} (paper eq. 20).
    const float* e = &energy[std::size_t(y + 1) * ex + 1];
    int k = 0;
    for (int dy : {-1, 1}) {
      for (int dx : {-1, 1}) {
        const float* ey = e + std::ptrdiff_t(dy) * ex;
        float* n = &norms[std::size_t(k++) * cells_x];
        for (int x = 0; x < cells_x; ++x) {
          const float block = e[x] + ey[x] + e[x + dx] + ey[x + dx];
          n[x] = 1.0f / std::sqrt(block + kEps);
        }
      }
    }
    std::fill(texture.begin(), texture.end(), 0.0f);
    const std::size_t row = std::size_t(y) * cells_x;
    // Features: the sum over the four truncated normalisations (x 0.5), i.e. the paper's
    // projection of the 4 x 27 features onto their sums over normalisations (sec. 6.3).
    for (int b = 0; b < kSensitiveBins; ++b) {
      sensitive_row(&hist[std::size_t(b) * cells + row], norms.data(), cells_x, planes[std::size_t(b)].ptr<float>(y),
                    texture.data());
    }
    for (int b = 0; b < kInsensitiveBins; ++b) {
      insensitive_row(&hist[std::size_t(b) * cells + row], &hist[std::size_t(b + kInsensitiveBins) * cells + row],
                      norms.data(), cells_x, planes[std::size_t(kSensitiveBins + b)].ptr<float>(y));
    }
    for (int n = 0; n < 4; ++n) {
      const float* t = &texture[std::size_t(n) * cells_x];
      float* out = planes[std::size_t(kSensitiveBins + kInsensitiveBins + n)].ptr<float>(y);
      for (int x = 0; x < cells_x; ++x) out[x] = kTextureWeight * t[x];
    }
  }
}

}  // namespace superion::vision
