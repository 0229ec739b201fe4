#include "superion/vision/track_metrics.h"

#include <algorithm>
#include <cmath>

namespace superion::vision {

double iou(const cv::Rect2d& a, const cv::Rect2d& b) {
  if (!(a.area() > 0.0) || !(b.area() > 0.0)) return 0.0;
  const double intersection = (a & b).area();
  const double union_area = a.area() + b.area() - intersection;
  return union_area > 0.0 ? intersection / union_area : 0.0;
}

double center_error_px(const cv::Rect2d& a, const cv::Rect2d& b) {
  const cv::Point2d ca{a.x + a.width / 2, a.y + a.height / 2};
  const cv::Point2d cb{b.x + b.width / 2, b.y + b.height / 2};
  return cv::norm(ca - cb);
}

double success_auc(const std::vector<double>& ious) {
  if (ious.empty()) return 0.0;
  constexpr int kThresholds = 21;  // 0, 0.05, ..., 1
  double sum = 0.0;
  for (int t = 0; t < kThresholds; ++t) {
    const double threshold = t / double(kThresholds - 1);
    int above = 0;
    for (double v : ious) above += v > threshold ? 1 : 0;
    sum += double(above) / double(ious.size());
  }
  return sum / kThresholds;
}

double precision_at(const std::vector<double>& center_errors_px, double threshold_px) {
  if (center_errors_px.empty()) return 0.0;
  int within = 0;
  for (double e : center_errors_px) within += e <= threshold_px ? 1 : 0;
  return double(within) / double(center_errors_px.size());
}

std::vector<double> success_curve(const std::vector<double>& ious) {
  std::vector<double> curve(kSuccessThresholds, 0.0);
  if (ious.empty()) return curve;
  for (int t = 0; t < kSuccessThresholds; ++t) {
    const double threshold = t / double(kSuccessThresholds - 1);
    int above = 0;
    for (double v : ious) above += v > threshold ? 1 : 0;
    curve[std::size_t(t)] = double(above) / double(ious.size());
  }
  return curve;
}

std::vector<double> precision_curve(const std::vector<double>& center_errors_px, int max_px) {
  std::vector<double> curve(std::size_t(std::max(max_px, 0) + 1), 0.0);
  for (std::size_t d = 0; d < curve.size(); ++d) curve[d] = precision_at(center_errors_px, double(d));
  return curve;
}

}  // namespace superion::vision
