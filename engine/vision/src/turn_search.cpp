#include "turn_search.h"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>

#include "image_window.h"
#include "superion/vision/fhog.h"

namespace superion::vision::detail {
namespace {

constexpr int kCellPx = 4;            // fHOG cell of the views
constexpr double kModelAreaPx = 512;  // every view is resampled to this area at the target's aspect
constexpr double kMeanRate = 0.1;     // the running mean's rate, per frame
constexpr int kWarmUpFrames = 3;      // frames of the mean before the gate can open

}  // namespace

void TurnSearch::describe(const cv::Mat& frame, const cv::Point2d& centre, const cv::Size2d& size, double angle,
                          cv::Mat& out) {
  const ImageWindow w = sample_window(frame, centre, size, model_size_, angle);
  const cv::Mat* gray = &w.pixels;
  if (w.pixels.channels() == 3) {
    cv::cvtColor(w.pixels, gray_, cv::COLOR_BGR2GRAY);
    gray = &gray_;
  }
  compute_fhog(*gray, kCellPx, planes_);
  const int per_plane = int(planes_[0].total());
  out.create(1, per_plane * int(planes_.size()), CV_32F);
  float* v = out.ptr<float>();
  for (const cv::Mat& plane : planes_) v = std::copy_n(plane.ptr<float>(), per_plane, v);
  out -= cv::mean(out)[0];
  const double norm = cv::norm(out);
  if (norm > 1e-12) {
    out /= norm;
  } else {
    out.setTo(0.0f);
  }
}

void TurnSearch::init(const cv::Mat& frame, const cv::Point2d& centre, const cv::Size2d& size, double angle) {
  // The view's model: the target's aspect at kModelAreaPx, in whole cells (at least two a side).
  const double f = std::sqrt(kModelAreaPx / size.area());
  model_size_ = {kCellPx * std::max(2, int(std::lround(size.width * f / kCellPx))),
                 kCellPx * std::max(2, int(std::lround(size.height * f / kCellPx)))};
  describe(frame, centre, size, angle, anchor_);
  mean_ = 0.0;
  count_ = 0;
}

double TurnSearch::similarity(const cv::Mat& frame, const cv::Point2d& centre, const cv::Size2d& size, double angle) {
  describe(frame, centre, size, angle, view_);
  return anchor_.dot(view_);
}

std::optional<double> TurnSearch::check(const cv::Mat& frame, const cv::Point2d& centre, const cv::Size2d& size,
                                        double angle) {
  if (!enabled() || anchor_.empty()) return std::nullopt;
  const double current = similarity(frame, centre, size, angle);
  std::optional<double> taken;
  double kept = current;
  if (count_ >= kWarmUpFrames && current < config_.search_gate * mean_) {
    // The whole circle, search_step_deg apart (the nearest whole number of turns to 360 / step).
    const int turns = std::max(2, int(std::lround(360.0 / config_.search_step_deg)));
    double best = current;
    int best_turn = 0;
    for (int k = 1; k < turns; ++k) {
      const double s = similarity(frame, centre, size, angle + 2.0 * CV_PI * k / turns);
      if (s > best) {
        best = s;
        best_turn = k;
      }
    }
    if (best_turn != 0 && best > current + config_.search_margin && best >= config_.search_accept * mean_) {
      taken = angle + 2.0 * CV_PI * best_turn / turns;
      kept = best;
    }
  }
  mean_ = count_ == 0 ? kept : mean_ + kMeanRate * (kept - mean_);
  ++count_;
  return taken;
}

}  // namespace superion::vision::detail
