#include "superion/vision/quad.h"

#include <algorithm>
#include <cmath>

namespace superion::vision {

Quad box_corners(const cv::Rect2d& box) {
  return {cv::Point2d{box.x, box.y}, cv::Point2d{box.x + box.width, box.y},
          cv::Point2d{box.x + box.width, box.y + box.height}, cv::Point2d{box.x, box.y + box.height}};
}

Quad box_corners(const OrientedBox& box) {
  const double c = std::cos(box.angle), s = std::sin(box.angle);
  const double hw = 0.5 * box.size.width, hh = 0.5 * box.size.height;
  Quad out;
  const double offsets[4][2] = {{-hw, -hh}, {hw, -hh}, {hw, hh}, {-hw, hh}};
  for (std::size_t i = 0; i < 4; ++i) {
    const double dx = offsets[i][0], dy = offsets[i][1];
    out[i] = {box.centre.x + c * dx - s * dy, box.centre.y + s * dx + c * dy};
  }
  return out;
}

cv::Size2d bounding_size(const cv::Size2d& size, double angle) {
  const double c = std::abs(std::cos(angle)), s = std::abs(std::sin(angle));
  return {c * size.width + s * size.height, s * size.width + c * size.height};
}

cv::Size2d ellipse_bounding_size(const cv::Size2d& size, double angle) {
  // The ellipse's extent along x is sqrt((a cos)^2 + (b sin)^2) for semi-axes a and b.
  const double c = std::cos(angle), s = std::sin(angle);
  const double w = size.width, h = size.height;
  return {std::sqrt(w * w * c * c + h * h * s * s), std::sqrt(w * w * s * s + h * h * c * c)};
}

OrientedBox oriented_box(const Quad& q) {
  const cv::Point2d across = (q[1] - q[0]) + (q[2] - q[3]);  // top and bottom, left to right
  const cv::Point2d centre = 0.25 * (q[0] + q[1] + q[2] + q[3]);
  return {centre,
          {0.5 * (cv::norm(q[1] - q[0]) + cv::norm(q[2] - q[3])), 0.5 * (cv::norm(q[3] - q[0]) + cv::norm(q[2] - q[1]))},
          std::atan2(across.y, across.x)};
}

Quad project(const cv::Matx33d& H, const Quad& quad) {
  Quad out;
  for (std::size_t i = 0; i < quad.size(); ++i) {
    const cv::Vec3d p = H * cv::Vec3d{quad[i].x, quad[i].y, 1.0};
    out[i] = cv::Point2d{p[0] / p[2], p[1] / p[2]};  // w = 0 gives inf, caught by is_convex_clockwise
  }
  return out;
}

double signed_area(const Quad& quad) {
  double twice_area = 0.0;
  for (std::size_t i = 0; i < quad.size(); ++i) {
    const cv::Point2d& a = quad[i];
    const cv::Point2d& b = quad[(i + 1) % quad.size()];
    twice_area += a.x * b.y - b.x * a.y;
  }
  return 0.5 * twice_area;
}

bool is_convex_clockwise(const Quad& quad) {
  for (const cv::Point2d& p : quad) {
    if (!std::isfinite(p.x) || !std::isfinite(p.y)) return false;
  }
  // Every turn must have the same (positive, clockwise on screen) sign; with four corners that also
  // excludes self-intersecting "bow ties", whose turns alternate in sign.
  for (std::size_t i = 0; i < quad.size(); ++i) {
    const cv::Point2d e1 = quad[(i + 1) % 4] - quad[i];
    const cv::Point2d e2 = quad[(i + 2) % 4] - quad[(i + 1) % 4];
    if (e1.cross(e2) <= 0.0) return false;
  }
  return true;
}

cv::Rect2d bounding_box(const Quad& quad) {
  double x0 = quad[0].x, x1 = quad[0].x, y0 = quad[0].y, y1 = quad[0].y;
  for (const cv::Point2d& p : quad) {
    x0 = std::min(x0, p.x);
    x1 = std::max(x1, p.x);
    y0 = std::min(y0, p.y);
    y1 = std::max(y1, p.y);
  }
  return {x0, y0, x1 - x0, y1 - y0};
}

cv::Rect2d clip_to_image(const cv::Rect2d& box, const cv::Size& size) {
  if (!std::isfinite(box.x) || !std::isfinite(box.y) || !std::isfinite(box.width) || !std::isfinite(box.height)) {
    return {};
  }
  const double x0 = std::clamp(box.x, 0.0, double(size.width));
  const double y0 = std::clamp(box.y, 0.0, double(size.height));
  const double x1 = std::clamp(box.x + box.width, 0.0, double(size.width));
  const double y1 = std::clamp(box.y + box.height, 0.0, double(size.height));
  if (!(x1 > x0) || !(y1 > y0)) return {x0, y0, 0.0, 0.0};
  return {x0, y0, x1 - x0, y1 - y0};
}

double mean_corner_distance(const Quad& a, const Quad& b) {
  double sum = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i) sum += cv::norm(a[i] - b[i]);
  return sum / double(a.size());
}

}  // namespace superion::vision
