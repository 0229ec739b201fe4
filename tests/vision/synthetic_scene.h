#pragma once
// Deterministic synthetic images for the vision tests and benchmarks: textured scenes that SIFT,
// PHOG and the trackers can work on, a target patch pasted into a background, and random feature
// maps for the correlation filters.
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include <cstdint>
#include <vector>

namespace superion::vision::testing {

// Random filled circles, rectangles and lines of many sizes and grey levels, lightly blurred:
// texture at every scale, like a cluttered seabed. Same seed, same image.
inline cv::Mat textured_image(const cv::Size& size, std::uint64_t seed, int shapes = 0) {
  cv::RNG rng(seed);
  cv::Mat image(size, CV_8UC3, cv::Scalar::all(double(rng.uniform(60, 190))));
  const int count = shapes > 0 ? shapes : size.area() / 400;
  const int max_radius = std::max(4, std::min(size.width, size.height) / 8);
  for (int i = 0; i < count; ++i) {
    const cv::Point centre{rng.uniform(0, size.width), rng.uniform(0, size.height)};
    const cv::Scalar colour{double(rng.uniform(0, 256)), double(rng.uniform(0, 256)), double(rng.uniform(0, 256))};
    const int radius = rng.uniform(2, max_radius);
    switch (rng.uniform(0, 3)) {
      case 0: cv::circle(image, centre, radius, colour, cv::FILLED, cv::LINE_AA); break;
      case 1:
        cv::rectangle(image, cv::Rect{centre.x - radius, centre.y - radius / 2, radius * 2, radius}, colour, cv::FILLED);
        break;
      default:
        cv::line(image, centre, centre + cv::Point{rng.uniform(-radius, radius), rng.uniform(-radius, radius)}, colour,
                 rng.uniform(1, 4), cv::LINE_AA);
    }
  }
  cv::GaussianBlur(image, image, cv::Size{0, 0}, 0.8);
  return image;
}

// `background` with `patch` pasted at `top_left` (the part of it inside the image).
inline cv::Mat paste(const cv::Mat& background, const cv::Mat& patch, const cv::Point& top_left) {
  cv::Mat frame = background.clone();
  const cv::Rect target = cv::Rect{top_left, patch.size()} & cv::Rect{0, 0, frame.cols, frame.rows};
  if (target.area() > 0) patch(cv::Rect{target.tl() - top_left, target.size()}).copyTo(frame(target));
  return frame;
}

// `background` with `patch` turned by `angle` radians (clockwise on screen) about its centre and
// pasted with that centre at `centre` (the patch's centre, edge coordinates, lands on `centre`).
inline cv::Mat paste_turned(const cv::Mat& background, const cv::Mat& patch, const cv::Point2d& centre, double angle) {
  const cv::Point2f middle{0.5f * float(patch.cols - 1), 0.5f * float(patch.rows - 1)};
  cv::Matx23d m = cv::getRotationMatrix2D(middle, -angle * 180.0 / CV_PI, 1.0);
  m(0, 2) += centre.x - 0.5 * patch.cols;
  m(1, 2) += centre.y - 0.5 * patch.rows;
  cv::Mat turned, mask;
  cv::warpAffine(patch, turned, m, background.size(), cv::INTER_LINEAR);
  cv::warpAffine(cv::Mat(patch.size(), CV_8UC1, cv::Scalar(255)), mask, m, background.size(), cv::INTER_NEAREST);
  cv::Mat frame = background.clone();
  turned.copyTo(frame, mask);
  return frame;
}

// `channels` CV_32F planes of `size`, uniform in [0, 1). Same seed, same planes.
inline std::vector<cv::Mat> random_planes(const cv::Size& size, int channels, std::uint64_t seed) {
  cv::RNG rng(seed);
  std::vector<cv::Mat> planes(static_cast<std::size_t>(channels));
  for (cv::Mat& p : planes) {
    p.create(size, CV_32F);
    rng.fill(p, cv::RNG::UNIFORM, 0.0, 1.0);
  }
  return planes;
}

}  // namespace superion::vision::testing
