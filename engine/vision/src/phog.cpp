#include "superion/vision/phog.h"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "config_check.h"
#include "superion/vision/frame.h"
#include "superion/vision/quad.h"

namespace superion::vision {
namespace {

constexpr int kMinPatchSidePx = 4;

// Orientation of the gradient (gx, gy) in [0, range) degrees, range 360 (signed) or 180 (unsigned).
double orientation_deg(float gx, float gy, double range_deg) {
  double angle = std::atan2(double(gy), double(gx)) * (180.0 / std::numbers::pi);  // (-180, 180]
  if (angle < 0.0) angle += 360.0;                                                  // [0, 360]
  if (range_deg < 360.0) angle = std::fmod(angle, 180.0);
  return angle;
}

}  // namespace

// A tiny negative atan2 plus 360 rounds to exactly 360 (and fmod can leave 180 - 0 = 180 in the
// unsigned case): without the wrap that would index bin `bins`, one past the end.
int orientation_bin(double angle_deg, const PhogConfig& config) {
  const int bin = static_cast<int>(angle_deg * config.bins / config.angle_range_deg);
  if (bin >= config.bins) return 0;
  return bin < 0 ? 0 : bin;
}

void PhogConfig::validate(std::string_view prefix) const {
  detail::require_in_range(prefix, "bins", bins, 1, 360);
  if (angle_range_deg != 180.0 && angle_range_deg != 360.0) {
    throw std::invalid_argument(detail::key_name(prefix, "angle_range_deg") + " = " + std::to_string(angle_range_deg) +
                                " must be 180 or 360");
  }
  detail::require_in_range(prefix, "levels", levels, 0, 4);
  detail::require_above(prefix, "canny_low", canny_low, 0.0, 1000.0);
  detail::require_in_range(prefix, "canny_high", canny_high, canny_low, 1000.0);
  if (max_side_px != 0) detail::require_in_range(prefix, "max_side_px", max_side_px, 8, 4096);
}

std::size_t phog_length(const PhogConfig& config) {
  std::size_t cells = 0;
  for (int level = 0; level <= config.levels; ++level) cells += std::size_t{1} << (2 * level);
  return cells * std::size_t(config.bins);
}

Result<Phog> compute_phog(const cv::Mat& gray_patch, const PhogConfig& config) {
  if (gray_patch.empty() || gray_patch.type() != CV_8UC1) return Result<Phog>::error("PHOG needs an 8-bit grey patch");
  if (gray_patch.cols < kMinPatchSidePx || gray_patch.rows < kMinPatchSidePx) {
    return Result<Phog>::error("PHOG patch " + std::to_string(gray_patch.cols) + "x" +
                               std::to_string(gray_patch.rows) + " is smaller than 4x4 pixels");
  }
  cv::Mat patch = gray_patch;
  const int longer = std::max(patch.cols, patch.rows);
  if (config.max_side_px > 0 && longer > config.max_side_px) {
    const double s = double(config.max_side_px) / longer;
    cv::resize(gray_patch, patch, cv::Size{std::max(kMinPatchSidePx, cvRound(patch.cols * s)),
                                           std::max(kMinPatchSidePx, cvRound(patch.rows * s))},
               0, 0, cv::INTER_AREA);
  }

  cv::Mat edges, gx, gy;
  cv::Canny(patch, edges, config.canny_low, config.canny_high);
  cv::Sobel(patch, gx, CV_32F, 1, 0, 3);
  cv::Sobel(patch, gy, CV_32F, 0, 1, 3);

  // Every edge pixel votes with its gradient magnitude into its orientation bin, in the cell that
  // holds it at each pyramid level (Bosch et al. 2007, sec. 2: level l has a 2^l x 2^l grid).
  Phog phog;
  phog.histogram.assign(phog_length(config), 0.0f);
  const int width = patch.cols, height = patch.rows;
  for (int y = 0; y < height; ++y) {
    const auto* edge_row = edges.ptr<std::uint8_t>(y);
    const auto* gx_row = gx.ptr<float>(y);
    const auto* gy_row = gy.ptr<float>(y);
    for (int x = 0; x < width; ++x) {
      if (edge_row[x] == 0) continue;
      const float magnitude = std::hypot(gx_row[x], gy_row[x]);
      if (!(magnitude > 0.0f)) continue;
      ++phog.edge_pixels;
      const int bin = orientation_bin(orientation_deg(gx_row[x], gy_row[x], config.angle_range_deg), config);
      std::size_t level_offset = 0;
      for (int level = 0; level <= config.levels; ++level) {
        const int cells_per_side = 1 << level;
        const int cx = x * cells_per_side / width;
        const int cy = y * cells_per_side / height;
        const std::size_t cell = level_offset + std::size_t(cy * cells_per_side + cx);
        phog.histogram[cell * std::size_t(config.bins) + std::size_t(bin)] += magnitude;
        level_offset += std::size_t(cells_per_side) * std::size_t(cells_per_side);
      }
    }
  }
  double total = 0.0;
  for (float v : phog.histogram) total += v;
  if (total > 0.0) {
    for (float& v : phog.histogram) v = static_cast<float>(v / total);
  }
  return phog;
}

Result<Phog> compute_phog(const cv::Mat& frame, const cv::Rect2d& roi, const PhogConfig& config) {
  if (Status s = check_frame(frame); !s) return s;
  const cv::Rect2d clipped = clip_to_image(roi, frame.size());
  const cv::Rect pixels{cvRound(clipped.x), cvRound(clipped.y), cvRound(clipped.width), cvRound(clipped.height)};
  const cv::Rect inside = pixels & cv::Rect{0, 0, frame.cols, frame.rows};
  if (inside.width < kMinPatchSidePx || inside.height < kMinPatchSidePx) {
    return Result<Phog>::error("PHOG ROI has less than 4x4 pixels inside the frame");
  }
  // Only the ROI is converted to grey (DAT checks a box on every frame; the frame can be much
  // larger). Grey conversion is per pixel, so this is the same as cropping the grey frame.
  if (frame.type() == CV_8UC3) {
    cv::Mat gray;
    cv::cvtColor(frame(inside), gray, cv::COLOR_BGR2GRAY);
    return compute_phog(gray, config);
  }
  const Result<cv::Mat> gray = to_gray8(frame);
  if (!gray) return gray.status();
  return compute_phog(gray.value()(inside), config);
}

double chi_square_distance(const std::vector<float>& a, const std::vector<float>& b) {
  if (a.size() != b.size()) return std::numeric_limits<double>::infinity();
  double distance = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    const double sum = double(a[i]) + double(b[i]);
    if (sum <= 0.0) continue;
    const double diff = double(a[i]) - double(b[i]);
    distance += diff * diff / sum;
  }
  return distance;
}

}  // namespace superion::vision
