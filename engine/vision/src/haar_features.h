#pragma once
// Struck's Haar-like features (Hare et al., TPAMI 2016, sec. 6.1): 6 types of feature (two edges,
// two lines, a checkerboard, centre-surround) at 2 scales on a 4 x 4 grid of positions inside the
// box, 192 values in [-1, 1], computed from an integral image. Internal to Struck.
#include <opencv2/core.hpp>

#include <array>
#include <vector>

namespace superion::vision::detail {

inline constexpr int kHaarFeatures = 192;

class HaarFeatures {
 public:
  HaarFeatures();

  // The integral image of the (8-bit grey) frame the next calls read.
  void set_image(const cv::Mat& gray8);
  // The features of boxes of `box_size` at whole-pixel `origins` (top-left corners; each box must
  // lie inside the image), one row of kHaarFeatures floats per box (CV_32F). All boxes share a
  // size, so every rectangle's corner offsets are computed once per call.
  void compute(const cv::Size& box_size, const std::vector<cv::Point>& origins, cv::Mat& out) const;

 private:
  // One rectangle of a feature, in units of the box size (x, y, w, h in [0, 1]), with its weight.
  struct Part {
    cv::Rect2f rect;
    float weight;
  };
  struct Feature {
    std::array<Part, 4> parts{};
    int count = 0;
  };

  std::vector<Feature> features_;
  cv::Mat integral_;  // CV_32S, (rows + 1) x (cols + 1)
};

}  // namespace superion::vision::detail
