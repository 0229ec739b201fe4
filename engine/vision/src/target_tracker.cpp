#include "superion/vision/target_tracker.h"

#include <opencv2/imgproc.hpp>

#include <chrono>
#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <stdexcept>

#include "colour_search.h"
#include "config_check.h"
#include "superion/vision/frame.h"
#include "superion/vision/phog.h"
#include "superion/vision/track_metrics.h"

namespace superion::vision {
namespace {

using Clock = std::chrono::steady_clock;

double elapsed_ms(Clock::time_point start) {
  return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

bool touches_border(const cv::Rect2d& box, const cv::Size& size, double margin_px) {
  return box.x <= margin_px || box.y <= margin_px || box.x + box.width >= size.width - margin_px ||
         box.y + box.height >= size.height - margin_px;
}

TargetTrackerConfig validated(TargetTrackerConfig config) {
  config.validate();
  return config;
}

std::unique_ptr<Tracker> new_tracker(const TargetTrackerConfig& config) {
  return std::move(make_tracker(config.tracker, config.trackers)).value();  // the name was validated
}

void append_note(TrackFrame& result, const std::string& text) {
  result.note += (result.note.empty() ? "" : "; ") + text;
}

void set_box(TrackFrame& result, const cv::Rect2d& box) {
  result.box = box;
  result.corners = box_corners(box);
}

// A tracked box: the corners of the tracker's turned box when it estimates the rotation (the
// servo then sees the target turn), else those of the upright box.
void set_tracked_box(TrackFrame& result, const cv::Rect2d& box, const Tracker& tracker) {
  result.box = box;
  const std::optional<OrientedBox> turned = tracker.oriented();
  result.corners = turned ? box_corners(*turned) : box_corners(box);
}

// The target in `frame` seen upright, in 8-bit grey: the turned box's pixels resampled into its own
// axes (bilinear, the border replicated), so that its PHOG compares with the upright model's.
// (cv::warpAffine, not the trackers' turned sample_window: DAT's frames may be 16-bit, float or
// 4-channel, which that one does not take.) The patch is sampled with kMargin pixels of context
// each side and converted to grey before the target's part is cut out: to_gray8 takes no image
// below 8 px a side, and a target of 7 px, which the upright box's PHOG takes, was lost on every
// frame once turned.
Result<cv::Mat> upright_gray_patch(const cv::Mat& frame, const OrientedBox& turned) {
  constexpr int kMargin = 4;
  const cv::Size size{std::max(1, int(std::lround(turned.size.width))), std::max(1, int(std::lround(turned.size.height)))};
  const double c = std::cos(turned.angle), s = std::sin(turned.angle);
  // The centre moved by at most half a pixel so that the patch's pixels lie on the frame's when
  // unturned, as the upright box's crop does (compute_phog rounds its corner to a whole pixel): a
  // turn near 0 then reads the crop's pixels, not a half-pixel bilinear blur of them.
  const cv::Point2d centre{std::round(turned.centre.x - 0.5 * size.width) + 0.5 * size.width,
                           std::round(turned.centre.y - 0.5 * size.height) + 0.5 * size.height};
  // Patch pixel centre (u, v) lies at (u + 0.5 - kMargin - W / 2, v + 0.5 - kMargin - H / 2) along
  // the turned axes from the centre (edge coordinates); frame pixel centres are at integer + 0.5.
  const double du = 0.5 - kMargin - 0.5 * size.width, dv = 0.5 - kMargin - 0.5 * size.height;
  const cv::Matx23d to_frame(c, -s, centre.x - 0.5 + c * du - s * dv, s, c, centre.y - 0.5 + s * du + c * dv);
  cv::Mat patch;
  cv::warpAffine(frame, patch, to_frame, {size.width + 2 * kMargin, size.height + 2 * kMargin},
                 cv::INTER_LINEAR | cv::WARP_INVERSE_MAP, cv::BORDER_REPLICATE);
  Result<cv::Mat> gray = to_gray8(patch);
  if (!gray) return gray;
  return gray.value()(cv::Rect{kMargin, kMargin, size.width, size.height});
}

}  // namespace

TrackerOptions dat_tracker_options() {
  TrackerOptions o;
  o.opencv_kcf.detect_threshold = 0.2;  // OpenCV's own default is 0.5
  for (KcfConfig* c : {&o.kcf, &o.bacf}) {
    c->rotation.enabled = true;
    c->rotation.small_turn_deg = 15.0;
  }
  return o;
}

std::string_view to_string(TrackMode mode) {
  switch (mode) {
    case TrackMode::detect: return "detect";
    case TrackMode::track: return "track";
    case TrackMode::lost: return "lost";
    case TrackMode::hold: return "hold";
  }
  return "unknown";
}

void TargetTrackerConfig::validate(std::string_view prefix) const {
  model.validate(detail::key_name(prefix, "model"));
  detector.validate(detail::key_name(prefix, "detector"));
  if (model.min_keypoints < detector.min_inliers) {
    throw std::invalid_argument(detail::key_name(prefix, "model.min_keypoints") + " = " +
                                std::to_string(model.min_keypoints) + " must be at least " +
                                detail::key_name(prefix, "detector.min_inliers") + " = " +
                                std::to_string(detector.min_inliers));
  }
  if (!is_tracker_name(tracker)) {
    std::string known;
    for (const std::string& n : tracker_names()) known += (known.empty() ? "" : ", ") + n;
    throw std::invalid_argument(detail::key_name(prefix, "tracker") + " = '" + tracker + "' is not one of: " + known);
  }
  trackers.validate(detail::key_name(prefix, "trackers"));
  detail::require_above(prefix, "phog_loss_threshold", phog_loss_threshold, 0.0, 2.0);
  detail::require_in_range(prefix, "phog_min_cell_px", phog_min_cell_px, 0.0, 256.0);
  detail::require_in_range(prefix, "psr_loss_threshold", psr_loss_threshold, 0.0, 1e6);
  detail::require_in_range(prefix, "confidence_drop_ratio", confidence_drop_ratio, 0.0, 0.999);
  detail::require_above(prefix, "confidence_mean_rate", confidence_mean_rate, 0.0, 1.0);
  detail::require_in_range(prefix, "border_margin_px", border_margin_px, 0.0, 100.0);
  detail::require_in_range(prefix, "phog_rescale_factor", phog_rescale_factor, 1.0, 2.0);
  detail::require_in_range(prefix, "hold_frames", hold_frames, 0, 1000);
  detail::require_in_range(prefix, "redetect_interval_frames", redetect_interval_frames, 0, 1'000'000);
  detail::require_above(prefix, "colour_min_ratio", colour_min_ratio, 0.0, 1.0);
}

TargetTracker::TargetTracker(TargetTrackerConfig config)
    : config_(validated(std::move(config))), detector_(config_.detector), tracker_(new_tracker(config_)) {}

TargetTracker::TargetTracker(TargetTracker&&) noexcept = default;
TargetTracker& TargetTracker::operator=(TargetTracker&&) noexcept = default;
TargetTracker::~TargetTracker() = default;

void TargetTracker::reset() {
  pending_frame_.reset();
  model_.reset();
  detector_.reset();
  job_detector_.reset();  // a running job keeps its own reference
  ready_job_.reset();
  ++generation_;
  tracker_->reset();
  colour_.reset();
  state_ = State::idle;
  frame_size_ = {};
  frames_since_detection_ = 0;
  held_frames_ = 0;
  confidence_mean_ = std::numeric_limits<double>::quiet_NaN();
}

Result<TrackFrame> TargetTracker::start(const cv::Mat& frame, const cv::Rect2d& roi) {
  const Clock::time_point start = Clock::now();
  // Everything is built aside and swapped in only when it all worked, so a refused ROI leaves the
  // current target as it was.
  Result<TargetModel> model = build_target_model(frame, roi, config_.model);
  if (!model) return model.status();
  std::unique_ptr<Tracker> tracker = new_tracker(config_);
  if (Status s = tracker->init(frame, model.value().roi); !s) return s;
  Detector detector(config_.detector);
  TrackFrame result;
  if (model.value().quality.textured) {
    if (Status s = detector.set_model(model.value()); !s) return s;
  } else {
    append_note(result, "textureless ROI (" + std::to_string(model.value().quality.keypoints) + " SIFT keypoints, " +
                            std::to_string(config_.model.min_keypoints) + " needed): no re-detection" +
                            (config_.colour_search ? "; if lost, a search by its colours" : ""));
  }
  std::unique_ptr<detail::ColourSearch> colour;
  if (config_.colour_search && !model.value().quality.textured) {
    colour = std::make_unique<detail::ColourSearch>();
    if (!colour->learn(frame, model.value().roi)) colour.reset();  // an ROI of the whole frame
  }
  std::shared_ptr<Detector> job_detector;
  if (config_.hand_out_redetections && model.value().quality.textured) {
    job_detector = std::make_shared<Detector>(config_.detector);
    if (Status s = job_detector->set_model(model.value()); !s) return s;
  }
  pending_frame_.reset();  // the old target's learning and re-detection no longer apply
  ready_job_.reset();
  ++generation_;
  model_ = std::make_unique<TargetModel>(std::move(model.value()));
  tracker_ = std::move(tracker);
  detector_ = std::move(detector);
  job_detector_ = std::move(job_detector);
  colour_ = std::move(colour);
  last_size_ = model_->roi.size();
  state_ = State::tracking;
  frame_size_ = model_->image_size;
  frames_since_detection_ = 0;
  held_frames_ = 0;
  confidence_mean_ = std::numeric_limits<double>::quiet_NaN();

  result.mode = TrackMode::track;
  set_box(result, model_->roi);
  result.image_size = frame_size_;
  result.phog_distance = 0.0f;
  result.processing_time_ms = elapsed_ms(start);
  return result;
}

TrackFrame TargetTracker::process(const cv::Mat& frame) {
  const Clock::time_point start = Clock::now();
  TrackFrame result;
  result.image_size = frame.empty() ? cv::Size{} : frame.size();
  auto finish = [&](TrackFrame r) {
    r.processing_time_ms = elapsed_ms(start);
    return r;
  };
  if (pending_frame_) {
    // The previous frame was not finished by the caller: finish it now, and say what its
    // re-detection did on this frame's result.
    const FrameFollowUp previous = finish_frame();
    if (previous.detection_ran) {
      result.detection_ran = true;
      result.inliers = previous.inliers;
      append_note(result, "previous frame: " + previous.note);
    }
  }
  if (!started()) {
    result.note = "no target: call start() with the operator's ROI";
    return finish(result);
  }
  if (Status s = check_frame(frame); !s) {
    result.note = "unusable frame: " + s.message();
    return finish(result);
  }
  if (frame.size() != frame_size_) {
    // The tracker's box means nothing in a resized stream; the detector works at any size, and the
    // colour search at the target's size scaled with the frame.
    result.note = "frame size changed; searching";
    if (frame_size_.area() > 0) {
      last_size_ = {last_size_.width * frame.cols / frame_size_.width, last_size_.height * frame.rows / frame_size_.height};
    }
    frame_size_ = frame.size();
    tracker_->reset();
    held_frames_ = 0;
    state_ = State::searching;
  }
  return finish(step(frame, std::move(result)));
}

TrackFrame TargetTracker::step(const cv::Mat& frame, TrackFrame result) {
  // 1. A periodic re-detection (drift correction) is due: it runs on this frame in finish_frame(),
  //    after the caller has acted on the tracker's box.
  const bool redetect = state_ == State::tracking && config_.redetect_interval_frames > 0 && detector_.has_model() &&
                        ++frames_since_detection_ >= config_.redetect_interval_frames;
  if (redetect) frames_since_detection_ = 0;
  pending_frame_ = PendingFrame{frame, redetect};

  // 2. The tracker's hypothesis, verified: the tracker is confident, the box is inside the image
  //    and its PHOG is close to the model's.
  std::optional<std::string> cause;
  cv::Rect2d box;
  std::optional<cv::Rect2d> tracker_box;  // where the tracker now is: its estimate, or the box it held
  if (!tracker_->initialized()) {
    cause = "no tracker running";
  } else if (const Result<TrackerUpdate> update = tracker_->estimate(frame); !update) {
    cause = update.error();
  } else {
    result.tracker_confidence = update.value().confidence;
    result.tracker_psr = update.value().psr;
    box = update.value().box;
    tracker_box = box;
    // A tracked target hidden for a moment: the tracker holds instead of following and learning
    // what is in front of it. The held box is the frame's box when nothing could find the target
    // again (no detector) and it is off the border (there the border rule decides: the frame pins
    // the box of a target leaving the view); otherwise the frame is lost, the tracker held. (A
    // textureless target lost on PHOG is not held while searched for: the tracker is then the only
    // way back, and its cues doubt many a correct frame there, docs/vision.md.)
    const std::optional<std::string> doubt = tracker_doubt(update.value());
    if (!doubt) held_frames_ = 0;
    std::optional<cv::Rect2d> held;
    // While searching with a detector, the tracker is held for as long as its cues doubt it (the
    // detector finds the target again; a tracker left to run would learn the cover and re-acquire
    // it), and coasts only within the first hold_frames.
    const bool may_hold = state_ == State::tracking ? held_frames_ < config_.hold_frames
                                                    : state_ == State::searching && detector_.has_model();
    if (config_.hold_frames > 0 && doubt && update.value().ok && may_hold) {
      held = tracker_->hold(held_frames_ < config_.hold_frames);
    }
    if (held) {
      tracker_box = *held;
      ++held_frames_;
      const bool at_border = config_.lose_at_border && touches_border(*held, frame_size_, config_.border_margin_px);
      if (!detector_.has_model() && !at_border) {
        result.mode = TrackMode::hold;
        set_tracked_box(result, *held, *tracker_);
        append_note(result, "the tracker holds (" + *doubt + "), frame " + std::to_string(held_frames_) + " of " +
                                std::to_string(config_.hold_frames) + ": coasting, not learning");
        return result;
      }
      cause = (at_border ? "at the image border: " : "") + *doubt + " (the tracker held)";
    } else {
      double rescale = 1.0;
      cause = loss_cause(frame, update.value(), result, rescale);
      if (!cause && rescale != 1.0) {
        if (const std::optional<cv::Rect2d> rescaled = tracker_->rescale(rescale)) {
          box = *rescaled;
          append_note(result, "box rescaled by " + std::to_string(rescale) + ": its PHOG passes at that size");
        } else {
          cause = "PHOG: the tracker could not take the size that passes";
        }
      }
    }
  }
  if (state_ == State::tracking) {
    if (!cause) {
      result.mode = TrackMode::track;
      set_tracked_box(result, box, *tracker_);
      remember_size(box);
      update_confidence_mean(result.tracker_confidence);
      return result;
    }
    state_ = State::searching;  // lost: search at once, on this same frame
    pending_frame_->redetect = false;  // that search is this frame's detection
    append_note(result, "lost: " + *cause);
  }

  // 3. Searching: the detector first; failing that, the tracker, kept running, when its box
  //    verifies again (a PHOG false alarm costs a frame, not the target).
  result.mode = TrackMode::lost;
  if (detector_.has_model()) {
    const Result<DetectionResult> detection = detector_.detect(frame);
    result.detection_ran = true;
    if (!detection) {
      append_note(result, "detection: " + detection.error());
    } else if (detection.value().found) {
      adopt_detection(frame, detection.value(), result);
      return result;
    } else {
      result.inliers = detection.value().inliers;
      result.matches = detection.value().matches;
      append_note(result, "not found: " + detection.value().reason);
    }
  } else if (!colour_) {
    append_note(result, "textureless model: no re-detection");
  }
  if (config_.reacquire_by_tracker && !cause && tracker_->initialized()) {
    state_ = State::tracking;
    result.mode = TrackMode::track;
    set_tracked_box(result, box, *tracker_);
    remember_size(box);
    append_note(result, "re-acquired: the tracked box verifies again");
    update_confidence_mean(result.tracker_confidence);
    return result;
  }
  if (colour_ && !detector_.has_model()) search_by_colour(frame, tracker_box, result);
  return result;
}

Result<double> TargetTracker::phog_distance(const cv::Mat& frame, const cv::Rect2d& box,
                                            const std::optional<OrientedBox>& turned) const {
  // A turn that moves the box's corners by less than half a pixel (the chord of the turn at the
  // half-diagonal, which a half turn does not bring back to 0) is upright here: the PHOG of the box
  // itself, as without the rotation filter, rather than of a resampled patch.
  const bool upright =
      !turned || std::hypot(turned->size.width, turned->size.height) * std::abs(std::sin(0.5 * turned->angle)) < 0.5;
  const int levels = phog_levels_for(upright ? box : cv::Rect2d{{0.0, 0.0}, turned->size});
  PhogConfig phog_config = config_.model.phog;
  phog_config.levels = levels;
  Result<Phog> phog = Result<Phog>::error("no patch");
  if (upright) {
    phog = compute_phog(frame, box, phog_config);
  } else {
    const Result<cv::Mat> patch = upright_gray_patch(frame, *turned);
    if (!patch) return Result<double>::error(patch.error());
    phog = compute_phog(patch.value(), phog_config);
  }
  if (!phog) return Result<double>::error(phog.error());
  return chi_square_distance(phog.value().histogram, model_->phog_by_levels[std::size_t(levels)].histogram);
}

std::optional<std::string> TargetTracker::tracker_doubt(const TrackerUpdate& update) const {
  // !(NaN < t): a cue the tracker does not give never fires.
  if (config_.psr_loss_threshold > 0.0 && update.psr < config_.psr_loss_threshold) {
    return "tracker PSR " + std::to_string(update.psr) + " < " + std::to_string(config_.psr_loss_threshold);
  }
  if (config_.confidence_drop_ratio > 0.0 && update.confidence < config_.confidence_drop_ratio * confidence_mean_) {
    return "tracker confidence " + std::to_string(update.confidence) + " < " +
           std::to_string(config_.confidence_drop_ratio) + " x its mean " + std::to_string(confidence_mean_);
  }
  return std::nullopt;
}

std::optional<std::string> TargetTracker::loss_cause(const cv::Mat& frame, const TrackerUpdate& update,
                                                     TrackFrame& result, double& rescale) const {
  rescale = 1.0;
  if (!update.ok) return "the tracker reports failure";
  // At the border the frame pins the box of a target that has left the view, and the PHOG of what
  // is left of it stays close to the model's: the box is kept only when the tracker's own peak
  // vouches for it (its PSR, at least psr_loss_threshold; the confidence cue below applies too).
  const bool at_border = config_.lose_at_border && touches_border(update.box, frame_size_, config_.border_margin_px);
  if (at_border && !(config_.psr_loss_threshold > 0.0 && std::isfinite(update.psr))) {
    return "the box reaches the image border (and the tracker gives no PSR to trust it there)";
  }
  // The tracker's own cues, when the detector can undo a loss or at the border.
  const std::optional<std::string> doubt = tracker_doubt(update);
  if (doubt && (detector_.has_model() || at_border)) return (at_border ? "at the image border: " : "") + *doubt;
  const std::optional<OrientedBox> turned = tracker_->oriented();
  const Result<double> distance = phog_distance(frame, update.box, turned);
  if (!distance) return "PHOG: " + distance.error();
  result.phog_distance = static_cast<float>(distance.value());
  if (distance.value() <= config_.phog_loss_threshold) return std::nullopt;
  // The box at a larger and a smaller size, when the tracker vouches for where it is and can take
  // another size: the better of the two is kept if it passes.
  const bool vouched = config_.psr_loss_threshold > 0.0 && std::isfinite(update.psr) && !doubt;
  if (config_.phog_rescale_factor > 1.0 && vouched && tracker_->rescalable()) {
    const cv::Point2d centre{update.box.x + 0.5 * update.box.width, update.box.y + 0.5 * update.box.height};
    double best = distance.value();
    for (const double factor : {config_.phog_rescale_factor, 1.0 / config_.phog_rescale_factor}) {
      const cv::Size2d size{factor * update.box.width, factor * update.box.height};
      const cv::Rect2d box =
          cv::Rect2d{centre.x - 0.5 * size.width, centre.y - 0.5 * size.height, size.width, size.height} &
          cv::Rect2d{0.0, 0.0, double(frame_size_.width), double(frame_size_.height)};
      std::optional<OrientedBox> scaled = turned;
      if (scaled) scaled->size = {factor * scaled->size.width, factor * scaled->size.height};
      const Result<double> d = box.area() > 0.0 ? phog_distance(frame, box, scaled) : Result<double>::error("empty");
      if (d && d.value() < best) {
        best = d.value();
        rescale = factor;
      }
    }
    if (best <= config_.phog_loss_threshold) {
      result.phog_distance = static_cast<float>(best);
      return std::nullopt;
    }
    rescale = 1.0;
  }
  return "PHOG distance " + std::to_string(distance.value()) + " > " + std::to_string(config_.phog_loss_threshold);
}

FrameFollowUp TargetTracker::finish_frame() {
  FrameFollowUp out;
  if (!pending_frame_) return out;
  const Clock::time_point start = Clock::now();
  const PendingFrame pending = std::move(*pending_frame_);
  pending_frame_.reset();
  if (tracker_->learning_pending()) {
    if (Status s = tracker_->learn(); !s) {
      out.note = "tracker learning: " + s.message();  // the tracker is reset: the next frame searches
    } else {
      out.learned = true;
    }
  }
  // Only while still tracking: a track lost on that frame has searched already.
  if (pending.redetect && state_ == State::tracking && detector_.has_model()) {
    if (config_.hand_out_redetections) {
      if (job_detector_ && !job_out_) {
        RedetectionJob job;
        job.frame_ = pending.frame;
        job.detector_ = job_detector_;
        job.generation_ = generation_;
        ready_job_ = std::move(job);
      }
    } else {
      apply_redetection(pending.frame, detector_.detect(pending.frame), out);
    }
  }
  out.processing_time_ms = elapsed_ms(start);
  return out;
}

void TargetTracker::apply_redetection(const cv::Mat& frame, const Result<DetectionResult>& detection,
                                      FrameFollowUp& out) {
  out.detection_ran = true;
  if (!detection) {
    out.note = "periodic re-detection: " + detection.error();
  } else if (!detection.value().found) {
    out.inliers = detection.value().inliers;
    out.note = "periodic re-detection did not find the target (" + detection.value().reason + "); the tracker carries on";
  } else {
    TrackFrame adopted;
    out.corrected = adopt_detection(frame, detection.value(), adopted);
    out.inliers = detection.value().inliers;
    out.note = out.corrected ? "periodic re-detection: tracker restarted at the detected box"
                             : "periodic re-detection found the target, but " + adopted.note;
  }
}

std::optional<RedetectionJob> TargetTracker::take_redetection() {
  std::optional<RedetectionJob> job = std::move(ready_job_);
  ready_job_.reset();
  if (job) job_out_ = true;
  return job;
}

FrameFollowUp TargetTracker::finish_redetection(const RedetectionJob& job, const Result<DetectionResult>& detection) {
  const Clock::time_point start = Clock::now();
  job_out_ = false;
  FrameFollowUp out;
  if (job.generation_ != generation_) {
    out.note = "periodic re-detection dropped: the target or its model changed while it ran";
  } else if (state_ != State::tracking) {
    out.note = "periodic re-detection dropped: the track was lost while it ran (the search has its own detection)";
  } else {
    apply_redetection(job.frame_, detection, out);
  }
  out.processing_time_ms = elapsed_ms(start);
  return out;
}

int TargetTracker::phog_levels_for(const cv::Rect2d& box) const {
  const int all = config_.model.phog.levels;
  if (config_.phog_min_cell_px <= 0.0) return all;
  const double side = std::min({box.width, box.height, model_->roi.width, model_->roi.height});
  // Level l divides each side in 2^l cells.
  int levels = 0;
  while (levels < all && side / double(1 << (levels + 1)) >= config_.phog_min_cell_px) ++levels;
  return levels;
}

bool TargetTracker::adopt_detection(const cv::Mat& frame, const DetectionResult& detection, TrackFrame& result) {
  result.inliers = detection.inliers;
  result.matches = detection.matches;
  // A tracker that estimates the rotation starts turned as the homography's corners are, so that
  // its corners go on from theirs; any other takes their upright box.
  if (!restart_at(frame, detection.box, result, oriented_box(detection.corners))) return false;
  result.corners = detection.corners;
  return true;
}

bool TargetTracker::restart_at(const cv::Mat& frame, const cv::Rect2d& box, TrackFrame& result,
                               const std::optional<OrientedBox>& turned) {
  const bool start_turned = turned && tracker_->rotates();
  if (Status s = start_turned ? tracker_->init(frame, *turned) : tracker_->init(frame, box); !s) {
    state_ = State::searching;
    result.mode = TrackMode::lost;
    append_note(result, "tracker init: " + s.message());
    return false;
  }
  state_ = State::tracking;
  frames_since_detection_ = 0;
  held_frames_ = 0;
  confidence_mean_ = std::numeric_limits<double>::quiet_NaN();  // a new start for the tracker
  remember_size(box);
  result.mode = TrackMode::detect;
  set_box(result, box);
  return true;
}

void TargetTracker::remember_size(const cv::Rect2d& box) {
  // A box along the border is clipped: the part of the target in view, not its size.
  if (!touches_border(box, frame_size_, 0.0)) last_size_ = box.size();
}

void TargetTracker::search_by_colour(const cv::Mat& frame, const std::optional<cv::Rect2d>& tracker_box,
                                     TrackFrame& result) {
  const std::optional<detail::ColourSearch::Candidate> candidate = colour_->find(frame, last_size_);
  if (!candidate) {
    append_note(result, "colour search: no box of the target's size fits the frame");
    return;
  }
  const std::string at = "at (" + std::to_string(int(std::lround(candidate->box.x))) + ", " +
                         std::to_string(int(std::lround(candidate->box.y))) + ")";
  const double needed = config_.colour_min_ratio * colour_->reference_contrast();
  if (!(candidate->contrast >= needed)) {
    append_note(result, "colour search: the best box, " + at + ", has a colour contrast " +
                            std::to_string(candidate->contrast) + " < " + std::to_string(needed));
    return;
  }
  const std::string found = "colour search: the target's colours " + at + " (contrast " +
                            std::to_string(candidate->contrast) + ")";
  // A tracker that can be moved keeps its model and looks there on the next frame, where its own
  // box must pass the checks to re-acquire the target: the colour box (found at a coarse scale)
  // only says where to look. One that is already there is left alone.
  if (tracker_->holdable()) {
    if (tracker_box && iou(*tracker_box, candidate->box) >= kColourAgreesIou) {
      append_note(result, found + ", where the tracker is");
      return;
    }
    if (tracker_->relocate(candidate->box)) {
      append_note(result, found + ": the tracker looks there next");
      return;
    }
  }
  // Others restart on it, when its PHOG passes.
  const Result<double> distance = phog_distance(frame, candidate->box);
  if (!distance) {
    append_note(result, found + ", but PHOG: " + distance.error());
  } else if (distance.value() > config_.phog_loss_threshold) {
    append_note(result, found + ", but its PHOG distance " + std::to_string(distance.value()) + " > " +
                            std::to_string(config_.phog_loss_threshold));
  } else if (restart_at(frame, candidate->box, result)) {
    result.phog_distance = static_cast<float>(distance.value());
    append_note(result, found + ", PHOG " + std::to_string(distance.value()) + ": tracker restarted");
  }
}

void TargetTracker::update_confidence_mean(float confidence) {
  if (!std::isfinite(confidence)) return;
  confidence_mean_ = std::isfinite(confidence_mean_)
                         ? (1.0 - config_.confidence_mean_rate) * confidence_mean_ + config_.confidence_mean_rate * confidence
                         : double(confidence);
}

Status TargetTracker::update_model(const cv::Mat& frame, const cv::Rect2d& roi) {
  if (!started()) return Status::error("no target to update: call start() first");
  if (held_frames_ > 0) {
    return Status::error("the tracker holds its box (its cues doubt it: the target covered?); the current model is kept");
  }
  Result<TargetModel> model = build_target_model(frame, roi, config_.model);
  if (!model) return model.status();
  if (!model.value().quality.textured && model_->quality.textured) {
    return Status::error("new ROI is textureless (" + std::to_string(model.value().quality.keypoints) +
                         " SIFT keypoints); the current model is kept");
  }
  if (model.value().quality.textured) {
    Detector detector(config_.detector);
    if (Status s = detector.set_model(model.value()); !s) return s;
    std::shared_ptr<Detector> job_detector;
    if (config_.hand_out_redetections) {
      // A new one: a job running on the old one keeps it until it ends.
      job_detector = std::make_shared<Detector>(config_.detector);
      if (Status s = job_detector->set_model(model.value()); !s) return s;
    }
    detector_ = std::move(detector);
    job_detector_ = std::move(job_detector);
    ready_job_.reset();
    ++generation_;
    colour_.reset();  // the detector is the way back now
  } else if (config_.colour_search) {
    auto colour = std::make_unique<detail::ColourSearch>();
    if (colour->learn(frame, model.value().roi)) colour_ = std::move(colour);  // else the old colours stay
  }
  model_ = std::make_unique<TargetModel>(std::move(model.value()));
  return Status::ok();
}

}  // namespace superion::vision
