#pragma once
// The target's four image corners and the geometry the detector and the tracker share.
#include <opencv2/core.hpp>

#include <array>

namespace superion::vision {

// Corners in image pixels, in the order TL, TR, BR, BL of the model ROI (the servo's features).
using Quad = std::array<cv::Point2d, 4>;

// The corners of an upright box, TL, TR, BR, BL (x + width and y + height are the far edges).
Quad box_corners(const cv::Rect2d& box);

// A box turned in the image plane: `size` in its own axes, about `centre` (edge coordinates, as a
// cv::Rect2d's centre), by `angle` radians, positive clockwise on screen (y down): the box's x axis
// points along (cos angle, sin angle).
struct OrientedBox {
  cv::Point2d centre;
  cv::Size2d size;
  double angle = 0.0;
};

// Its corners, TL, TR, BR, BL of the box before turning (clockwise on screen, as box_corners).
Quad box_corners(const OrientedBox& box);

// The size of the upright bounding box of a box of `size` turned by `angle` radians.
cv::Size2d bounding_size(const cv::Size2d& size, double angle);

// The size of the upright bounding box of the ellipse inscribed in a box of `size` turned by
// `angle` radians: the upright box of a turned target that does not fill its box's corners (a
// person, a bag, a vehicle seen from above). The same as bounding_size at whole quarter turns; a
// square's is the square at every angle.
cv::Size2d ellipse_bounding_size(const cv::Size2d& size, double angle);

// The turned box that stands for a quad (a detection's projected ROI): centred at the corners'
// mean, turned as the mean of its top and bottom edges, as wide as their mean length and as high
// as the mean of the left and right edges.
OrientedBox oriented_box(const Quad& quad);

// Maps each corner through the homography H (x' = H x in homogeneous coordinates).
Quad project(const cv::Matx33d& H, const Quad& quad);

// Shoelace area; positive when the corners run clockwise on screen (y down), as box_corners does.
double signed_area(const Quad& quad);

// True when all four corners are finite and the polygon is strictly convex and clockwise on screen,
// i.e. not flipped, folded or collapsed.
bool is_convex_clockwise(const Quad& quad);

// Minimal upright box containing the corners (not clipped).
cv::Rect2d bounding_box(const Quad& quad);

// `box` intersected with the image rectangle [0, size.width] x [0, size.height]; may be empty.
cv::Rect2d clip_to_image(const cv::Rect2d& box, const cv::Size& size);

// Mean distance between corresponding corners, pixels.
double mean_corner_distance(const Quad& a, const Quad& b);

}  // namespace superion::vision
