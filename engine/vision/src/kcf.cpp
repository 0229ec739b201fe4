#include "superion/vision/kcf.h"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <utility>
#include <vector>

#include "background_aware_filter.h"
#include "color_histogram.h"
#include "config_check.h"
#include "image_window.h"
#include "scale_filter.h"
#include "superion/vision/correlation.h"
#include "superion/vision/fhog.h"
#include "turn_search.h"

namespace superion::vision {
namespace {

// a / b element-wise for full complex spectra (CV_32FC2); b is k^{xx} + lambda, never zero.
cv::Mat complex_divide(const cv::Mat& a, const cv::Mat& b) {
  cv::Mat out(a.size(), CV_32FC2);
  for (int r = 0; r < a.rows; ++r) {
    const cv::Vec2f* pa = a.ptr<cv::Vec2f>(r);
    const cv::Vec2f* pb = b.ptr<cv::Vec2f>(r);
    cv::Vec2f* po = out.ptr<cv::Vec2f>(r);
    for (int c = 0; c < a.cols; ++c) {
      const float den = pb[c][0] * pb[c][0] + pb[c][1] * pb[c][1];
      po[c] = {(pa[c][0] * pb[c][0] + pa[c][1] * pb[c][1]) / den, (pa[c][1] * pb[c][0] - pa[c][0] * pb[c][1]) / den};
    }
  }
  return out;
}

// The rotation filter is the scale filter's machinery over turns: steps of step_deg as the factor
// e^step, whose log is the turn (ScaleFilter::Axis::rotation); sampled_angles of the
// number_of_angles turns sampled, as sampled_scales of the scales (fDSST's interpolation).
ScaleFilterConfig as_filter(const RotationFilterConfig& r) {
  ScaleFilterConfig c;
  c.number_of_scales = r.number_of_angles;
  c.sampled_scales = r.sampled_angles;
  c.scale_step = std::exp(r.step_deg * CV_PI / 180.0);
  c.sigma_factor = r.sigma_factor;
  c.lambda = r.lambda;
  c.learning_rate = r.learning_rate;
  return c;
}

// `v` turned by `angle` (clockwise on screen): an offset along a turned target's axes in the
// frame's axes; turn(v, -angle) takes a frame offset into the target's axes.
cv::Point2d turn(const cv::Point2d& v, double angle) {
  const double c = std::cos(angle), s = std::sin(angle);
  return {c * v.x - s * v.y, s * v.x + c * v.y};
}

class Kcf final : public Tracker {
 public:
  explicit Kcf(const KcfConfig& config)
      : config_(config),
        background_aware_(config_.background_aware),
        scale_filter_(config_.scale, config_.use_color),
        // The turns are judged on fHOG alone: colour says nothing of the orientation, and with its
        // channels the filter took about 1.7 times as long (docs/vision.md, "The rotation filter").
        rotation_filter_(as_filter(config_.rotation), /*use_color=*/false, detail::ScaleFilter::Axis::rotation,
                         config_.rotation.max_angle_deg * CV_PI / 180.0, config_.rotation.anchor_weight),
        turn_search_(config_.rotation),
        histogram_(config_.color_histogram.bins) {
    config_.validate();
  }
  [[nodiscard]] std::string_view name() const override { return background_aware() ? "bacf" : "kcf"; }

 protected:
  [[nodiscard]] Input input() const override {
    return config_.use_color || config_.color_histogram.enabled ? Input::bgr8 : Input::gray8;
  }

  void do_init(const cv::Mat& frame, const cv::Rect2d& box) override {
    do_init_turned(frame, {{box.x + 0.5 * box.width, box.y + 0.5 * box.height}, box.size(), 0.0});
  }
  [[nodiscard]] bool rotates() const override { return config_.rotation.enabled; }
  void do_init_turned(const cv::Mat& frame, const OrientedBox& box) override {
    const int cell = config_.cell_size_px;
    target_size_ = box.size;
    centre_ = box.centre - cv::Point2d{0.5, 0.5};  // pixel-centre coordinates
    scale_ = 1.0;
    angle_ = box.angle;
    velocity_ = {0.0, 0.0};
    turn_velocity_ = 0.0;
    // Template: the padded window, shrunk so that sqrt(area) <= template_size_px or enlarged so
    // that sqrt(area) >= min_template_size_px (between the two it is worked on at its own
    // resolution, so the cost follows the target's size), in cells rounded up to sizes the DFT is
    // fast for.
    const cv::Size2d window{target_size_.width * (1.0 + config_.padding), target_size_.height * (1.0 + config_.padding)};
    const double to_template = template_scale(std::sqrt(window.area()));
    cells_ = {cv::getOptimalDFTSize(std::max(2, int(std::ceil(window.width * to_template / cell)))),
              cv::getOptimalDFTSize(std::max(2, int(std::ceil(window.height * to_template / cell))))};
    patch_size_ = {cells_.width * cell, cells_.height * cell};
    window_size_ = {patch_size_.width / to_template, patch_size_.height / to_template};  // frame px at scale 1

    cosine_window_ = cosine_window(cells_);
    // Label std in cells (sec. 5.1; the reference code's output_sigma_factor * sqrt(prod(target)) / cell).
    const double sigma = config_.output_sigma_factor * std::sqrt(target_size_.area()) * to_template / cell;
    const cv::Mat labels = gaussian_labels(cells_, sigma);
    exclusion_radius_ = std::max(1, int(std::ceil(3.0 * sigma)));

    const Sample x = features(frame, centre_);
    if (background_aware()) {
      // The filter's support: the target's box in cells (at least one), centred in the window.
      const cv::Size support{std::clamp(int(std::lround(target_size_.width * to_template / cell)), 1, cells_.width),
                             std::clamp(int(std::lround(target_size_.height * to_template / cell)), 1, cells_.height)};
      background_aware_.init(labels, {(cells_.width - support.width) / 2, (cells_.height - support.height) / 2,
                                      support.width, support.height});
      background_aware_.learn(spectra_, 1.0);
    } else {
      cv::dft(labels, labels_spectrum_, cv::DFT_COMPLEX_OUTPUT);
      model_ = x.spectra;
      alpha_spectrum_ = train(model_);
    }
    histogram_.clear();
    log_factors_.clear();
    if (config_.color_histogram.enabled) histogram_.learn(patch_, target_in_patch(x), 1.0);
    if (config_.scale.enabled) scale_filter_.init(frame, centre_, target_size_, taken_turn());
    if (config_.rotation.enabled) rotation_filter_.init(frame, centre_, target_size_, angle_);
    if (config_.rotation.enabled && turn_search_.enabled()) turn_search_.init(frame, centre_, target_size_, angle_);
  }

  TrackerUpdate do_update(const cv::Mat& frame) override {
    // 1. Detection (eq. 22): the response over all cyclic shifts of the window at the last
    //    position, f(z) = F^-1(F(k^{xz}) . alpha^) (kernelized) or F^-1(sum_c conj(g^_c) . z^_c)
    //    (background-aware), and its peak, refined below a cell.
    held_centre_ = centre_;  // also the previous position, for the velocity
    held_scale_ = scale_;
    held_angle_ = angle_;
    held_velocity_ = velocity_;
    held_turn_velocity_ = turn_velocity_;
    held_log_factors_ = log_factors_;
    const Sample z = features(frame, clamp_to(frame, centre_ + config_.motion_prediction * velocity_));
    cv::Mat response;
    if (background_aware()) {
      response = background_aware_.response(spectra_);
    } else {
      cv::Mat k_spectrum, response_spectrum;
      cv::dft(gaussian_correlation(model_, z.spectra, config_.kernel_sigma), k_spectrum, cv::DFT_COMPLEX_OUTPUT);
      cv::mulSpectrums(k_spectrum, alpha_spectrum_, response_spectrum, 0);
      cv::idft(response_spectrum, response, cv::DFT_SCALE | cv::DFT_REAL_OUTPUT);
    }
    // With the colour model (Staple): the per-pixel foreground likelihood of the
    // same window, averaged over a box of the target's size at every cell shift of the response
    // (aligned with it: shift d moves the box by d cells from the window's centre), merged as
    // (1 - alpha) CF + alpha score. The peak of the merged response gives the translation; the
    // confidence and the PSR stay the correlation response's, at that peak.
    ResponsePeak peak;
    if (config_.color_histogram.enabled && !histogram_.empty()) {
      histogram_.likelihood(patch_, likelihood_);
      cv::integral(likelihood_, likelihood_integral_, CV_64F);  // also for the colour scale rescue
      const cv::Size2d box = target_in_patch(z).size();
      const cv::Mat scores = detail::box_mean_scores(
          likelihood_integral_, {0.5 * (patch_.cols - 1), 0.5 * (patch_.rows - 1)}, box, config_.cell_size_px, cells_);
      const double alpha = config_.color_histogram.merge_factor;
      cv::addWeighted(response, 1.0 - alpha, scores, alpha, 0.0, merged_);
      peak = find_peak(merged_, exclusion_radius_);
      cv::Point at;
      cv::minMaxLoc(merged_, nullptr, nullptr, nullptr, &at);
      peak.value = response.at<float>(at);
      peak.psr = peak_to_sidelobe_ratio(response, at, exclusion_radius_);
    } else {
      peak = find_peak(response, exclusion_radius_);
    }
    // A shift of d cells moves the target by d * cell template px = d * cell * (window / patch) frame px,
    // along the window's axes (turned by the target's angle).
    const double px_per_cell_x = config_.cell_size_px * z.window.width / patch_size_.width;
    const double px_per_cell_y = config_.cell_size_px * z.window.height / patch_size_.height;
    const cv::Point2d shift = turn({peak.shift.x * px_per_cell_x, peak.shift.y * px_per_cell_y}, taken_turn());
    centre_ = clamp_to(frame, z.centre + shift);
    velocity_ += config_.velocity_rate * ((centre_ - held_centre_) - velocity_);

    // 2. Scale (DSST) at the new position, and the colour model's rescue for a target that
    //    changes its shape.
    if (config_.scale.enabled) {
      scale_ = scale_filter_.estimate(frame, centre_, scale_, taken_turn());
      if (config_.color_scale.enabled && config_.color_histogram.enabled && !histogram_.empty()) rescue_scale(z);
    }
    // 3. The in-plane rotation at the new position and scale.
    if (config_.rotation.enabled) {
      const RotationFilterConfig& r = config_.rotation;
      // About the predicted turn (RotationFilterConfig::prediction); the translation and scale
      // samples keep the last angle (predicting theirs too cost 0.002 of the thirteen-copy measure).
      angle_ = rotation_filter_.estimate(frame, centre_, scale_, rotation_filter_.clamp(angle_ + r.prediction * turn_velocity_));
      turn_velocity_ += r.velocity_rate * (std::remainder(angle_ - held_angle_, 2.0 * CV_PI) - turn_velocity_);
      // A turn lost: the angle jumps to where the target looks as first seen (TurnSearch), and the
      // turn rate starts again from there. A hold does not undo the search's running mean: through
      // a cover it follows the falling similarity, so that the gate does not open as the target
      // comes out in part (undone, it cost Bag's thirteen copies 0.005 over 16 runs: docs/vision.md).
      const cv::Size2d size{target_size_.width * scale_, target_size_.height * scale_};
      if (const std::optional<double> found = turn_search_.check(frame, centre_, size, angle_)) {
        angle_ = rotation_filter_.clamp(*found);
        turn_velocity_ = 0.0;
      }
    }

    TrackerUpdate result;
    result.box = box();
    result.confidence = float(peak.value);
    result.psr = float(peak.psr);
    result.ok = std::isfinite(peak.value) && std::isfinite(peak.psr);
    learn_frame_ = frame;  // a reference: learning at the new position and scale comes in do_learn
    return result;
  }

  [[nodiscard]] bool splits_learning() const override { return true; }
  [[nodiscard]] bool rescalable() const override { return config_.scale.enabled; }
  // The translation and scale filters then learn at the new size (do_learn).
  cv::Rect2d do_rescale(double factor) override {
    scale_ = scale_filter_.clamp(scale_ * factor);
    return box();
  }
  [[nodiscard]] bool holdable() const override { return true; }
  cv::Rect2d do_hold(bool coast) override {
    // Coasting: where it was, moved on by the predicted motion (none without motion_prediction).
    centre_ = coast ? clamp_to(learn_frame_, held_centre_ + config_.motion_prediction * held_velocity_) : held_centre_;
    learn_frame_.release();
    scale_ = held_scale_;
    angle_ = held_angle_;
    velocity_ = held_velocity_;
    turn_velocity_ = held_turn_velocity_;
    log_factors_ = held_log_factors_;  // the colour scale rescue's history without the frame
    return box();
  }
  cv::Rect2d do_relocate(const cv::Rect2d& to) override {
    // Undone as by a hold when the last estimate's learning is pending (after one, already so).
    if (!learn_frame_.empty()) {
      learn_frame_.release();
      scale_ = held_scale_;
      angle_ = held_angle_;
      log_factors_ = held_log_factors_;
    }
    // The tracker's centre is pixel-centre (box()); the size at the same aspect, such that the
    // upright box of the target, turned as it is (box()), has the area of `to`.
    centre_ = {to.x + 0.5 * to.width - 0.5, to.y + 0.5 * to.height - 0.5};
    const double factor = std::sqrt(to.area() / ellipse_bounding_size(target_size_, taken_turn()).area());
    scale_ = config_.scale.enabled ? scale_filter_.clamp(factor) : scale_;
    velocity_ = {};
    turn_velocity_ = 0.0;
    return box();
  }
  // The turn the tracker samples and reports: the rotation filter's estimate angle_, small turns
  // taken only in part (RotationFilterConfig::small_turn_deg). The rotation filter itself samples
  // at angle_, so its estimate is not held back by this.
  [[nodiscard]] double taken_turn() const {
    const double small = config_.rotation.small_turn_deg * CV_PI / 180.0;
    if (small <= 0.0) return angle_;
    const double r = angle_ / small;
    return angle_ * (1.0 - std::exp(-r * r));
  }
  // The box of the current centre and scale (frame px, pixel-centre centre); turned, the upright
  // bounding box of the ellipse inscribed in the turned box. (The turned box's own bounding box
  // widens a near-square loose box at every turn: on the bag, whose first box already bounds a
  // turned one, it cost 0.02 of the thirteen-copy measure; docs/vision.md, "The rotation filter".)
  [[nodiscard]] cv::Rect2d box() const {
    const cv::Size2d size = ellipse_bounding_size({target_size_.width * scale_, target_size_.height * scale_}, taken_turn());
    return {centre_.x + 0.5 - 0.5 * size.width, centre_.y + 0.5 - 0.5 * size.height, size.width, size.height};
  }
  [[nodiscard]] std::optional<OrientedBox> do_oriented() const override {
    if (!config_.rotation.enabled) return std::nullopt;
    return OrientedBox{{centre_.x + 0.5, centre_.y + 0.5}, {target_size_.width * scale_, target_size_.height * scale_},
                       taken_turn()};
  }

  // 3. Learning at the estimated position and scale: new coefficients (eq. 17), then linear
  //    interpolation of the model and of the coefficients (sec. 5.4). The background-aware
  //    filter interpolates the model's spectra and learns the filter from them (the paper's code).
  void do_learn() override {
    const cv::Mat frame = std::move(learn_frame_);
    learn_frame_.release();
    const Sample x = features(frame, centre_);
    if (background_aware()) {
      background_aware_.learn(spectra_, config_.interp_factor);
    } else {
      const cv::Mat alpha = train(x.spectra);
      interpolate(model_, x.spectra, config_.interp_factor);
      cv::addWeighted(alpha_spectrum_, 1.0 - config_.interp_factor, alpha, config_.interp_factor, 0.0,
                      alpha_spectrum_);
    }
    if (config_.scale.enabled) scale_filter_.learn(frame, centre_, scale_, taken_turn());
    if (config_.rotation.enabled) rotation_filter_.learn(frame, centre_, scale_, angle_);
    if (config_.color_histogram.enabled) {
      histogram_.learn(patch_, target_in_patch(x), config_.color_histogram.learning_rate);
    }
  }

  void do_reset() override {
    model_ = {};
    background_aware_ = detail::BackgroundAwareFilter(config_.background_aware);
    alpha_spectrum_.release();
    histogram_.clear();
    log_factors_.clear();
    learn_frame_.release();
    velocity_ = {0.0, 0.0};
    turn_velocity_ = 0.0;
    angle_ = 0.0;
    turn_search_.clear();
  }

 private:
  [[nodiscard]] bool background_aware() const { return config_.filter == TranslationFilter::background_aware; }
  // `p` (pixel-centre coordinates) moved inside the frame.
  static cv::Point2d clamp_to(const cv::Mat& frame, const cv::Point2d& p) {
    return {std::clamp(p.x, 0.0, double(frame.cols - 1)), std::clamp(p.y, 0.0, double(frame.rows - 1))};
  }

  struct Sample {
    FeatureSpectra spectra;  // kernelized filter only (the background-aware one's are in spectra_)
    cv::Point2d centre;  // frame px of the window actually sampled
    cv::Size2d window;
  };

  // fHOG of the window at `centre` (window_size_ x scale frame px, resampled to the template),
  // times the cosine window, transformed: CCS-packed for the kernelized filter (Sample::spectra),
  // full complex spectra into spectra_ for the background-aware one.
  Sample features(const cv::Mat& frame, const cv::Point2d& centre) {
    const detail::ImageWindow w = detail::sample_window(
        frame, centre, {window_size_.width * scale_, window_size_.height * scale_}, patch_size_, taken_turn());
    patch_ = w.pixels;  // for the colour histogram
    if (w.pixels.channels() == 1) {
      compute_fhog(w.pixels, config_.cell_size_px, planes_);
    } else {
      cv::cvtColor(w.pixels, gray_, cv::COLOR_BGR2GRAY);
      compute_fhog(gray_, config_.cell_size_px, planes_);
    }
    if (w.pixels.channels() == 3 && config_.use_color) {
      // Colour: the CIE Lab mean of every cell, centred and scaled to [-0.5, 0.5], as three more
      // channels (fHOG sees only grey edges; a bright or coloured target on texture needs this).
      // (Lab of the cell's mean colour: the cells are small, and it costs a 16th of the pixels.)
      detail::cell_means(w.pixels, config_.cell_size_px, cell_colors_);
      detail::append_lab_planes(cell_colors_, planes_);
    }
    if (background_aware()) {
      detail::BackgroundAwareFilter::transform(planes_, cosine_window_, spectra_);
      return {{}, w.centre, w.size};
    }
    return {to_spectra(planes_, cosine_window_), w.centre, w.size};
  }

  // The target's box in the patch of `s` (patch px, edge coordinates): the current centre and size
  // mapped from frame px by the window's resampling.
  [[nodiscard]] cv::Rect2d target_in_patch(const Sample& s) const {
    const double fx = patch_size_.width / s.window.width, fy = patch_size_.height / s.window.height;
    const cv::Point2d offset = turn(centre_ - s.centre, -taken_turn());
    const cv::Point2d c{0.5 * (patch_size_.width - 1) + offset.x * fx, 0.5 * (patch_size_.height - 1) + offset.y * fy};
    const cv::Size2d size{target_size_.width * scale_ * fx, target_size_.height * scale_ * fy};
    return {c.x + 0.5 - 0.5 * size.width, c.y + 0.5 - 0.5 * size.height, size.width, size.height};
  }

  // The colour scale rescue (ColorScaleConfig): the box factor the likelihood of the last window
  // (likelihood_integral_, of z's patch) prefers at the new centre and scale, the median of the last
  // `frames` of them in log, and a pull towards it when that is beyond min_log_ratio.
  void rescue_scale(const Sample& z) {
    const ColorScaleConfig& c = config_.color_scale;
    const double fx = patch_size_.width / z.window.width, fy = patch_size_.height / z.window.height;
    const cv::Point2d offset = turn(centre_ - z.centre, -taken_turn());
    const cv::Point2d centre{0.5 * (patch_size_.width - 1) + offset.x * fx, 0.5 * (patch_size_.height - 1) + offset.y * fy};
    const cv::Size2d size{target_size_.width * scale_ * fx, target_size_.height * scale_ * fy};
    log_factors_.push_back(
        std::log(detail::best_box_factor(likelihood_integral_, centre, size, c.search_steps, c.step)));
    if (int(log_factors_.size()) > c.frames) log_factors_.erase(log_factors_.begin());
    if (int(log_factors_.size()) < c.frames) return;
    std::vector<double> sorted = log_factors_;
    const auto middle = sorted.begin() + std::ptrdiff_t(sorted.size() / 2);
    std::nth_element(sorted.begin(), middle, sorted.end());
    if (std::abs(*middle) > c.min_log_ratio) {
      scale_ = scale_filter_.clamp(scale_ * std::exp(c.pull * *middle));
      log_factors_.clear();
    }
  }

  // Frame px to template px for a window of sqrt(area) `side` frame px: shrunk to
  // template_size_px when larger, enlarged to min_template_size_px when smaller (fHOG needs enough
  // cells over a small target: at 4 px cells an 8x25 px target would cover 2x6), else 1.
  [[nodiscard]] double template_scale(double side) const {
    if (side > config_.template_size_px) return config_.template_size_px / side;
    if (side < config_.min_template_size_px) return config_.min_template_size_px / side;
    return 1.0;
  }

  // Kernel ridge regression in the Fourier domain: alpha^ = y^ / (k^{xx} + lambda) (eq. 17).
  cv::Mat train(const FeatureSpectra& x) const {
    cv::Mat k_spectrum;
    cv::dft(gaussian_correlation(x, x, config_.kernel_sigma), k_spectrum, cv::DFT_COMPLEX_OUTPUT);
    k_spectrum += cv::Scalar(config_.lambda, 0.0);
    return complex_divide(labels_spectrum_, k_spectrum);
  }

  KcfConfig config_;
  detail::BackgroundAwareFilter background_aware_;
  std::vector<cv::Mat> spectra_;  // the last sample's spectra, for the background-aware filter
  detail::ScaleFilter scale_filter_;
  detail::ScaleFilter rotation_filter_;
  detail::TurnSearch turn_search_;
  detail::ColorHistogram histogram_;
  cv::Size2d target_size_;  // at init, frame px
  cv::Point2d centre_;      // pixel-centre coordinates
  double scale_ = 1.0;
  double angle_ = 0.0;      // radians, clockwise on screen: the rotation filter's estimate (taken_turn())
  cv::Point2d velocity_;    // frame px per frame, smoothed (motion_prediction)
  double turn_velocity_ = 0.0;  // radians per frame, smoothed (RotationFilterConfig::prediction)
  cv::Point2d held_centre_, held_velocity_;  // before the last estimate (hold)
  double held_scale_ = 1.0, held_angle_ = 0.0, held_turn_velocity_ = 0.0;
  cv::Size cells_, patch_size_;
  cv::Size2d window_size_;  // frame px at scale 1
  cv::Mat cosine_window_, labels_spectrum_, alpha_spectrum_;
  FeatureSpectra model_;
  int exclusion_radius_ = 1;
  std::vector<cv::Mat> planes_;  // reused feature buffers
  cv::Mat gray_, cell_colors_;
  cv::Mat patch_;                // the last sampled window (template px, 8-bit), for the histogram
  cv::Mat likelihood_, likelihood_integral_, merged_;  // reused buffers
  cv::Mat learn_frame_;  // the estimated frame until do_learn
  std::vector<double> log_factors_;  // the colour scale rescue's last factors, log
  std::vector<double> held_log_factors_;  // before the last estimate (hold)
};

}  // namespace

void ScaleFilterConfig::validate(std::string_view prefix) const {
  detail::require_in_range(prefix, "number_of_scales", number_of_scales, 1, 65);
  if (number_of_scales % 2 == 0) {
    throw std::invalid_argument(detail::key_name(prefix, "number_of_scales") + " = " + std::to_string(number_of_scales) +
                                " must be odd (the middle scale is the current one)");
  }
  detail::require_in_range(prefix, "sampled_scales", sampled_scales, 1, number_of_scales);
  if (sampled_scales % 2 == 0) {
    throw std::invalid_argument(detail::key_name(prefix, "sampled_scales") + " = " + std::to_string(sampled_scales) +
                                " must be odd (the middle sample is the current scale)");
  }
  detail::require_above(prefix, "scale_step", scale_step, 1.0, 1.5);
  detail::require_above(prefix, "sigma_factor", sigma_factor, 0.0, 10.0);
  detail::require_above(prefix, "lambda", lambda, 0.0, 1.0);
  detail::require_above(prefix, "learning_rate", learning_rate, 0.0, 1.0);
  detail::require_in_range(prefix, "model_area_px", model_area_px, 64.0, 4096.0);
  detail::require_in_range(prefix, "max_model_area_px", max_model_area_px, model_area_px, 16384.0);
  detail::require_above(prefix, "model_area_fraction", model_area_fraction, 0.0, 1.0);
  detail::require_above(prefix, "min_scale", min_scale, 0.0, 1.0);
  detail::require_in_range(prefix, "max_scale", max_scale, 1.0, 100.0);
}

void BackgroundAwareConfig::validate(std::string_view prefix) const {
  detail::require_above(prefix, "lambda", lambda, 0.0, 1e3);
  detail::require_above(prefix, "penalty", penalty, 0.0, 1e3);
  detail::require_in_range(prefix, "penalty_growth", penalty_growth, 1.0, 100.0);
  detail::require_in_range(prefix, "max_penalty", max_penalty, penalty, 1e8);
  detail::require_in_range(prefix, "iterations", iterations, 1, 20);
}

void KcfConfig::validate(std::string_view prefix) const {
  detail::require_in_range(prefix, "cell_size_px", cell_size_px, 1, 16);
  detail::require_in_range(prefix, "padding", padding, 0.0, 5.0);
  detail::require_in_range(prefix, "template_size_px", template_size_px, 32.0, 512.0);
  detail::require_in_range(prefix, "min_template_size_px", min_template_size_px, 16.0, template_size_px);
  detail::require_above(prefix, "kernel_sigma", kernel_sigma, 0.0, 10.0);
  detail::require_above(prefix, "lambda", lambda, 0.0, 1.0);
  detail::require_above(prefix, "interp_factor", interp_factor, 0.0, 1.0);
  detail::require_above(prefix, "output_sigma_factor", output_sigma_factor, 0.0, 1.0);
  detail::require_in_range(prefix, "motion_prediction", motion_prediction, 0.0, 1.0);
  detail::require_above(prefix, "velocity_rate", velocity_rate, 0.0, 1.0);
  if (filter != TranslationFilter::kernelized && filter != TranslationFilter::background_aware) {
    throw std::invalid_argument(detail::key_name(prefix, "filter") + " is not a known translation filter");
  }
  background_aware.validate(detail::key_name(prefix, "background_aware"));
  scale.validate(detail::key_name(prefix, "scale"));
  rotation.validate(detail::key_name(prefix, "rotation"));
  color_histogram.validate(detail::key_name(prefix, "color_histogram"));
  color_scale.validate(detail::key_name(prefix, "color_scale"));
}

void RotationFilterConfig::validate(std::string_view prefix) const {
  detail::require_in_range(prefix, "number_of_angles", number_of_angles, 3, 65);
  if (number_of_angles % 2 == 0) {
    throw std::invalid_argument(detail::key_name(prefix, "number_of_angles") + " = " +
                                std::to_string(number_of_angles) + " must be odd (the middle turn is the current angle)");
  }
  detail::require_in_range(prefix, "sampled_angles", sampled_angles, 3, number_of_angles);
  if (sampled_angles % 2 == 0) {
    throw std::invalid_argument(detail::key_name(prefix, "sampled_angles") + " = " + std::to_string(sampled_angles) +
                                " must be odd (the middle sample is the current angle)");
  }
  detail::require_above(prefix, "step_deg", step_deg, 0.0, 10.0);
  detail::require_above(prefix, "max_angle_deg", max_angle_deg, 0.0, 180.0);
  detail::require_above(prefix, "sigma_factor", sigma_factor, 0.0, 10.0);
  detail::require_above(prefix, "lambda", lambda, 0.0, 1.0);
  detail::require_above(prefix, "learning_rate", learning_rate, 0.0, 1.0);
  detail::require_in_range(prefix, "anchor_weight", anchor_weight, 0.0, 1.0);
  detail::require_in_range(prefix, "small_turn_deg", small_turn_deg, 0.0, 90.0);
  detail::require_in_range(prefix, "prediction", prediction, 0.0, 1.0);
  detail::require_above(prefix, "velocity_rate", velocity_rate, 0.0, 1.0);
  if (!(search_step_deg == 0.0 || (search_step_deg >= 10.0 && search_step_deg <= 90.0))) {
    throw std::invalid_argument(detail::key_name(prefix, "search_step_deg") + " = " + std::to_string(search_step_deg) +
                                " must be 0 (no turn search) or within [10, 90]");
  }
  detail::require_above(prefix, "search_gate", search_gate, 0.0, 1.0);
  detail::require_in_range(prefix, "search_margin", search_margin, 0.0, 1.0);
  detail::require_in_range(prefix, "search_accept", search_accept, 0.0, 1.0);
}

void ColorScaleConfig::validate(std::string_view prefix) const {
  detail::require_in_range(prefix, "search_steps", search_steps, 1, 100);
  detail::require_above(prefix, "step", step, 1.0, 1.5);
  detail::require_in_range(prefix, "frames", frames, 1, 100);
  detail::require_above(prefix, "min_log_ratio", min_log_ratio, 0.0, search_steps * std::log(step));
  detail::require_above(prefix, "pull", pull, 0.0, 1.0);
}

void ColorHistogramConfig::validate(std::string_view prefix) const {
  detail::require_in_range(prefix, "bins", bins, 2, 64);
  detail::require_in_range(prefix, "merge_factor", merge_factor, 0.0, 1.0);
  detail::require_above(prefix, "learning_rate", learning_rate, 0.0, 1.0);
}

KcfConfig bacf_config() {
  KcfConfig c;
  c.filter = TranslationFilter::background_aware;
  c.color_histogram.merge_factor = 0.2;
  c.color_scale.enabled = true;
  c.scale.max_model_area_px = 3072.0;
  c.scale.model_area_fraction = 0.16;
  c.motion_prediction = 1.0;
  return c;
}

std::unique_ptr<Tracker> make_kcf_tracker(const KcfConfig& config) { return std::make_unique<Kcf>(config); }

}  // namespace superion::vision
