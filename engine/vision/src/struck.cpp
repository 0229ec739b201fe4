#include "superion/vision/struck.h"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <vector>

#include "config_check.h"
#include "haar_features.h"
#include "struck_svm.h"
#include "superion/vision/track_metrics.h"

namespace superion::vision {
namespace {

detail::StruckSvmParams svm_params(const StruckConfig& c) {
  return {c.svm_c, c.kernel_sigma, c.budget, c.process_old_steps, c.optimize_steps};
}

bool inside(const cv::Rect& box, const cv::Size& size) {
  return box.x >= 0 && box.y >= 0 && box.x + box.width <= size.width && box.y + box.height <= size.height;
}

class Struck final : public Tracker {
 public:
  explicit Struck(const StruckConfig& config) : config_(config), svm_(svm_params(config)) { config_.validate(); }
  [[nodiscard]] std::string_view name() const override { return "struck"; }

 protected:
  [[nodiscard]] Input input() const override { return Input::gray8; }

  void do_init(const cv::Mat& frame, const cv::Rect2d& box) override {
    svm_.reset();
    working_scale_ = std::min(1.0, config_.working_target_px / std::sqrt(box.area()));
    set_frame(frame);
    // Whole working pixels (the output space is integer translations), inside the working image.
    const cv::Size size{std::clamp(int(std::lround(box.width * working_scale_)), 1, working_.cols),
                        std::clamp(int(std::lround(box.height * working_scale_)), 1, working_.rows)};
    box_ = {std::clamp(int(std::lround(box.x * working_scale_)), 0, working_.cols - size.width),
            std::clamp(int(std::lround(box.y * working_scale_)), 0, working_.rows - size.height), size.width, size.height};
    learn();
  }

  TrackerUpdate do_update(const cv::Mat& frame) override {
    set_frame(frame);
    // Detection: the translation y maximising F(x, y) over the dense grid within the radius (sec. 3).
    std::vector<cv::Point> candidates;
    const int r = int(config_.search_radius_px), step = config_.search_step_px;
    for (int dy = -r; dy <= r; dy += step) {
      for (int dx = -r; dx <= r; dx += step) {
        if (dx * dx + dy * dy > config_.search_radius_px * config_.search_radius_px) continue;
        const cv::Point c = box_.tl() + cv::Point{dx, dy};
        if (inside({c, box_.size()}, working_.size())) candidates.push_back(c);
      }
    }
    TrackerUpdate result;
    if (!candidates.empty()) {
      haar_.compute(box_.size(), candidates, features_);
      const cv::Mat scores = svm_.scores(features_);
      cv::Point best;
      double best_score = 0.0;
      cv::minMaxLoc(scores, nullptr, &best_score, nullptr, &best);
      box_ = {candidates[std::size_t(best.y)], box_.size()};
      result.confidence = float(best_score);
      result.ok = std::isfinite(best_score);
      learn();
    }
    result.box = {box_.x / working_scale_, box_.y / working_scale_, box_.width / working_scale_, box_.height / working_scale_};
    return result;
  }

  void do_reset() override { svm_.reset(); }

 private:
  void set_frame(const cv::Mat& gray) {
    if (working_scale_ < 1.0) {
      cv::resize(gray, working_, cv::Size{}, working_scale_, working_scale_, cv::INTER_AREA);
    } else {
      working_ = gray;
    }
    haar_.set_image(working_);
  }

  // Learning at the current box: a support pattern of the box (first) and polar samples around it,
  // rounded to whole pixels, with the loss Delta(y, y_i) = 1 - IoU (sec. 3.2), then LaRank's steps.
  void learn() {
    std::vector<cv::Point> samples{box_.tl()};
    for (int ring = 1; ring <= config_.training_rings; ++ring) {
      const double radius = config_.training_radius_px * ring / config_.training_rings;
      for (int a = 0; a < config_.training_angles; ++a) {
        const double angle = 2.0 * CV_PI * a / config_.training_angles;
        const cv::Point s = box_.tl() + cv::Point{int(std::lround(radius * std::cos(angle))), int(std::lround(radius * std::sin(angle)))};
        if (s != box_.tl() && inside({s, box_.size()}, working_.size())) samples.push_back(s);
      }
    }
    if (samples.size() < 2) return;
    std::vector<double> losses(samples.size());
    for (std::size_t i = 0; i < samples.size(); ++i) losses[i] = 1.0 - iou(cv::Rect2d{cv::Rect{samples[i], box_.size()}}, cv::Rect2d{box_});
    cv::Mat features;
    haar_.compute(box_.size(), samples, features);
    svm_.learn(features, losses);
  }

  StruckConfig config_;
  detail::StruckSvm svm_;
  detail::HaarFeatures haar_;
  double working_scale_ = 1.0;
  cv::Mat working_;   // the grey frame at the working scale
  cv::Rect box_;      // working px
  cv::Mat features_;  // candidates' features, reused
};

}  // namespace

void StruckConfig::validate(std::string_view prefix) const {
  detail::require_in_range(prefix, "working_target_px", working_target_px, 8.0, 512.0);
  detail::require_in_range(prefix, "search_radius_px", search_radius_px, 1.0, 200.0);
  detail::require_in_range(prefix, "search_step_px", search_step_px, 1, 10);
  detail::require_in_range(prefix, "training_rings", training_rings, 1, 20);
  detail::require_in_range(prefix, "training_angles", training_angles, 4, 64);
  detail::require_in_range(prefix, "training_radius_px", training_radius_px, 1.0, 400.0);
  detail::require_above(prefix, "svm_c", svm_c, 0.0, 1e6);
  detail::require_above(prefix, "kernel_sigma", kernel_sigma, 0.0, 100.0);
  detail::require_in_range(prefix, "budget", budget, 2, 10000);
  detail::require_in_range(prefix, "process_old_steps", process_old_steps, 0, 100);
  detail::require_in_range(prefix, "optimize_steps", optimize_steps, 0, 100);
}

std::unique_ptr<Tracker> make_struck_tracker(const StruckConfig& config) { return std::make_unique<Struck>(config); }

}  // namespace superion::vision
