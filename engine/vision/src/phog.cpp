#include "superion/vision/phog.h"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "config_check.h"
#include "image_window.h"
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
  detail::require_in_range(prefix, "contrast_reference", contrast_reference, 0.0, 128.0);
  detail::require_above(prefix, "min_threshold_scale", min_threshold_scale, 0.0, 1.0);
  if (max_side_px != 0) detail::require_in_range(prefix, "max_side_px", max_side_px, 8, 4096);
}

std::size_t phog_length(const PhogConfig& config) {
  std::size_t cells = 0;
  for (int level = 0; level <= config.levels; ++level) cells += std::size_t{1} << (2 * level);
  return cells * std::size_t(config.bins);
}

namespace {

// The PHOG of an 8-bit grey patch already at its working size.
Phog phog_of(const cv::Mat& patch, const PhogConfig& config) {
  // One pair of Sobel derivatives (16-bit, exact for 8-bit pixels) for both Canny's edges and the
  // votes: Canny given them does not compute its own, and the votes need no float copies. The
  // replicated border is the one Canny uses for the derivatives it computes itself; isolated, so
  // that a patch which is a view of a frame (the model's ROI of a grey frame) never sees the
  // pixels around it, as a patch copied out of a colour frame cannot: the model's PHOG and the
  // tracked box's are computed alike.
  thread_local cv::Mat edges, gx, gy;
  cv::Sobel(patch, gx, CV_16S, 1, 0, 3, 1.0, 0.0, cv::BORDER_REPLICATE | cv::BORDER_ISOLATED);
  cv::Sobel(patch, gy, CV_16S, 0, 1, 3, 1.0, 0.0, cv::BORDER_REPLICATE | cv::BORDER_ISOLATED);
  // Canny's thresholds follow the patch's contrast below contrast_reference: the same target seen
  // darker (less light, more water between) keeps its edges instead of losing the weaker ones.
  double threshold_scale = 1.0;
  if (config.contrast_reference > 0.0) {
    cv::Scalar mean, stddev;
    cv::meanStdDev(patch, mean, stddev);
    threshold_scale = std::clamp(stddev[0] / config.contrast_reference, config.min_threshold_scale, 1.0);
  }
  cv::Canny(gx, gy, edges, config.canny_low * threshold_scale, config.canny_high * threshold_scale);

  // Every edge pixel votes with its gradient magnitude into its orientation bin, in the cell that
  // holds it at each pyramid level (Bosch et al. 2007, sec. 2: level l has a 2^l x 2^l grid).
  Phog phog;
  phog.histogram.assign(phog_length(config), 0.0f);
  const int width = patch.cols, height = patch.rows;
  for (int y = 0; y < height; ++y) {
    const auto* edge_row = edges.ptr<std::uint8_t>(y);
    const auto* gx_row = gx.ptr<std::int16_t>(y);
    const auto* gy_row = gy.ptr<std::int16_t>(y);
    for (int x = 0; x < width; ++x) {
      if (edge_row[x] == 0) continue;
      const float dx = gx_row[x], dy = gy_row[x];
      const float magnitude = std::sqrt(dx * dx + dy * dy);  // exact enough: whole numbers below 2^11
      if (!(magnitude > 0.0f)) continue;
      ++phog.edge_pixels;
      const int bin = orientation_bin(orientation_deg(dx, dy, config.angle_range_deg), config);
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

// The size a patch of `size` is shrunk to: the longer side max_side_px, the same shape.
cv::Size working_size(const cv::Size& size, const PhogConfig& config) {
  const int longer = std::max(size.width, size.height);
  if (config.max_side_px <= 0 || longer <= config.max_side_px) return size;
  const double s = double(config.max_side_px) / longer;
  return {std::max(kMinPatchSidePx, cvRound(size.width * s)), std::max(kMinPatchSidePx, cvRound(size.height * s))};
}

}  // namespace

Result<Phog> compute_phog(const cv::Mat& gray_patch, const PhogConfig& config) {
  if (gray_patch.empty() || gray_patch.type() != CV_8UC1) return Result<Phog>::error("PHOG needs an 8-bit grey patch");
  if (gray_patch.cols < kMinPatchSidePx || gray_patch.rows < kMinPatchSidePx) {
    return Result<Phog>::error("PHOG patch " + std::to_string(gray_patch.cols) + "x" +
                               std::to_string(gray_patch.rows) + " is smaller than 4x4 pixels");
  }
  const cv::Size size = working_size(gray_patch.size(), config);
  if (size == gray_patch.size()) return phog_of(gray_patch, config);
  cv::Mat patch;
  cv::resize(gray_patch, patch, size, 0, 0, cv::INTER_AREA);
  return phog_of(patch, config);
}

Result<Phog> compute_phog(const cv::Mat& frame, const cv::Rect2d& roi, const PhogConfig& config) {
  if (Status s = check_frame(frame); !s) return s;
  const cv::Rect2d clipped = clip_to_image(roi, frame.size());
  const cv::Rect pixels{cvRound(clipped.x), cvRound(clipped.y), cvRound(clipped.width), cvRound(clipped.height)};
  const cv::Rect inside = pixels & cv::Rect{0, 0, frame.cols, frame.rows};
  if (inside.width < kMinPatchSidePx || inside.height < kMinPatchSidePx) {
    return Result<Phog>::error("PHOG ROI has less than 4x4 pixels inside the frame");
  }
  // DAT checks a box on every frame: an 8-bit grey or BGR ROI is shrunk straight from the frame
  // (area averaging), and only the shrunk patch is made grey (per pixel and linear, so this is
  // the grey ROI shrunk, up to the rounding). With the single pair of derivatives below,
  // BM_Phog/200 (a 200 px ROI shrunk to 128) takes 0.135 ms instead of 0.35 ms.
  if (frame.type() == CV_8UC3 || frame.type() == CV_8UC1) {
    const cv::Size size = working_size(inside.size(), config);
    cv::Mat patch = frame(inside);
    if (size != inside.size()) {
      const cv::Point2d centre{inside.x + 0.5 * (inside.width - 1), inside.y + 0.5 * (inside.height - 1)};
      patch = detail::sample_window(frame, centre, inside.size(), size).pixels;
    }
    if (patch.channels() == 1) return phog_of(patch, config);
    cv::Mat gray;
    cv::cvtColor(patch, gray, cv::COLOR_BGR2GRAY);
    return phog_of(gray, config);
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
