#include "haar_features.h"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>

namespace superion::vision::detail {

HaarFeatures::HaarFeatures() {
  // Feature f centred at grid point (cx, cy) with side s (fractions of the box): the weights of its
  // parts sum to zero, so every feature is a difference of mean intensities, in [-1, 1] after the
  // division by 255.
  for (float s : {0.2f, 0.4f}) {
    for (float cy : {0.2f, 0.4f, 0.6f, 0.8f}) {
      for (float cx : {0.2f, 0.4f, 0.6f, 0.8f}) {
        const float x0 = cx - 0.5f * s, y0 = cy - 0.5f * s, h = 0.5f * s, t = s / 3.0f;
        const auto part = [](float x, float y, float w, float hh, float weight) { return Part{{x, y, w, hh}, weight}; };
        // Left/right edge, top/bottom edge.
        features_.push_back({{part(x0, y0, h, s, 1), part(x0 + h, y0, h, s, -1)}, 2});
        features_.push_back({{part(x0, y0, s, h, 1), part(x0, y0 + h, s, h, -1)}, 2});
        // Vertical and horizontal lines: the middle third against the outer two.
        features_.push_back({{part(x0, y0, t, s, 0.5f), part(x0 + t, y0, t, s, -1), part(x0 + 2 * t, y0, t, s, 0.5f)}, 3});
        features_.push_back({{part(x0, y0, s, t, 0.5f), part(x0, y0 + t, s, t, -1), part(x0, y0 + 2 * t, s, t, 0.5f)}, 3});
        // Checkerboard (diagonal).
        features_.push_back({{part(x0, y0, h, h, 0.5f), part(x0 + h, y0, h, h, -0.5f), part(x0, y0 + h, h, h, -0.5f),
                              part(x0 + h, y0 + h, h, h, 0.5f)},
                             4});
        // Centre-surround: the middle half against the whole square (which contains it).
        features_.push_back({{part(x0 + 0.25f * s, y0 + 0.25f * s, h, h, 1), part(x0, y0, s, s, -1)}, 2});
      }
    }
  }
}

void HaarFeatures::set_image(const cv::Mat& gray8) { cv::integral(gray8, integral_, CV_32S); }

void HaarFeatures::compute(const cv::Size& box_size, const std::vector<cv::Point>& origins, cv::Mat& out) const {
  // Each rectangle as four offsets into the integral image, relative to the box origin, and the
  // weight / (area * 255) that turns its sum into its share of the feature value.
  struct Corners {
    int tl, tr, bl, br;
    float scale;
  };
  const int stride = int(integral_.step1());
  std::vector<Corners> corners;
  std::vector<int> first(features_.size() + 1, 0);
  for (std::size_t f = 0; f < features_.size(); ++f) {
    for (int p = 0; p < features_[f].count; ++p) {
      const Part& part = features_[f].parts[std::size_t(p)];
      const int x0 = int(std::lround(part.rect.x * box_size.width)), y0 = int(std::lround(part.rect.y * box_size.height));
      const int x1 = std::max(x0 + 1, int(std::lround((part.rect.x + part.rect.width) * box_size.width)));
      const int y1 = std::max(y0 + 1, int(std::lround((part.rect.y + part.rect.height) * box_size.height)));
      const float area = float((x1 - x0) * (y1 - y0));
      corners.push_back({y0 * stride + x0, y0 * stride + x1, y1 * stride + x0, y1 * stride + x1, part.weight / (area * 255.0f)});
    }
    first[f + 1] = int(corners.size());
  }
  out.create(int(origins.size()), kHaarFeatures, CV_32F);
  const int* base = integral_.ptr<int>();
  for (std::size_t i = 0; i < origins.size(); ++i) {
    CV_DbgAssert(origins[i].x >= 0 && origins[i].y >= 0 && origins[i].x + box_size.width < integral_.cols &&
                 origins[i].y + box_size.height < integral_.rows);
    const int* at = base + origins[i].y * stride + origins[i].x;
    float* row = out.ptr<float>(int(i));
    for (std::size_t f = 0; f < features_.size(); ++f) {
      float value = 0.0f;
      for (int c = first[f]; c < first[f + 1]; ++c) {
        const Corners& k = corners[std::size_t(c)];
        value += k.scale * float(at[k.br] - at[k.tr] - at[k.bl] + at[k.tl]);
      }
      row[f] = value;
    }
  }
}

}  // namespace superion::vision::detail
