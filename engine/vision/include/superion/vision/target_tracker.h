#pragma once
// TargetTracker: DAT, the detect-and-track state machine (Figure 2 of the paper). The operator's
// ROI becomes the target model and starts the tracker; every tracked frame compares the PHOG of
// the tracked box with the model's, and a large distance (or the tracker's own failure, or the box
// reaching the image border) means the track is lost: the detector searches the frame until it
// finds the target again and re-initialises the tracker with the detected box. A periodic
// re-detection corrects drift. Pure: no threads, no clock but the per-frame timing.
//
// The work a frame's result does not need comes after it: process(frame) gives the box (tracker
// estimate + loss checks), finish_frame() then lets the tracker learn from the frame and runs a
// due periodic re-detection on it. A caller that acts on the box first (the engine publishes the
// velocity command) calls finish_frame() after acting; one that does not need the split just calls
// process(), which finishes the previous frame first (same results, same total work, provided the
// previous frame's pixels are still there: the frame is kept by reference, so a caller that reads
// every frame into one reused buffer calls finish_frame() before refilling it).
#include <opencv2/core.hpp>

#include <cstdint>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <string_view>

#include "superion/common/result.h"
#include "superion/vision/detector.h"
#include "superion/vision/quad.h"
#include "superion/vision/target_model.h"
#include "superion/vision/tracker.h"
#include "superion/vision/tracker_factory.h"

namespace superion::vision {
namespace detail {
class ColourSearch;
}

// Same values as the wire type TrackState's mode. hold: the target was tracked but is not seen on
// this frame (the tracker's cues doubt it, a cover); the box is the last one moved on by the
// predicted motion, for at most TargetTrackerConfig::hold_frames frames.
enum class TrackMode : std::uint8_t { detect = 0, track = 1, lost = 2, hold = 3 };
std::string_view to_string(TrackMode mode);

// DAT's trackers: the stand-alone defaults, except that OpenCV's KCF carries on at lower peaks
// (DAT has its own loss check; below its threshold OpenCV's KCF stops moving and adapting) and our
// KCF (kcf, bacf) estimates the target's in-plane rotation, small turns taken only in part
// (rotation.small_turn_deg 15; docs/vision.md, "The rotation filter").
TrackerOptions dat_tracker_options();

struct TargetTrackerConfig {
  TargetModelConfig model{};
  DetectorConfig detector{};
  std::string tracker = "bacf";  // a name of tracker_names()
  TrackerOptions trackers = dat_tracker_options();
  double phog_loss_threshold = 0.9;    // chi-square PHOG distance above which the track is lost, (0, 2]
  // The PHOG check uses only the pyramid levels whose cells keep at least this many pixels on the
  // shorter side of the box (and of the model's ROI): a 4x4 grid over a 8x25 px box has cells of
  // 2x6 px, whose orientation histograms are noise, so a small target would be declared lost on
  // correct frames. Level 0 (the whole box) is always used. 0 = always every level. [0, 256]
  double phog_min_cell_px = 8.0;
  // Second loss cues, the tracker's own, used when the target can be re-detected (a textured
  // model) and at the image border (lose_at_border): elsewhere on a textureless target a loss
  // cannot be undone by the detector, and these cues also fire on hard but correct frames. A
  // tracker without them (NaN) gives no cue; 0 = off.
  // Peak-to-sidelobe ratio (TrackerUpdate::psr, our KCF's) below this is lost. [0, 1e6]
  double psr_loss_threshold = 3.0;
  // Confidence (our KCF: the correlation peak; Struck: the SVM score) below this fraction of its
  // running mean over the tracked frames is lost: a sudden drop, as when the target is covered. [0, 1)
  double confidence_drop_ratio = 0.5;
  double confidence_mean_rate = 0.1;  // learning rate of that running mean, (0, 1]
  // A tracked box within border_margin_px of the image edge is lost unless the tracker vouches for
  // it: a PSR (psr_loss_threshold > 0) that passes, and so does the confidence cue. There the frame
  // pins the box of a target that has left the view, while that of a target half out of view is
  // right (docs/vision.md, "At the image border"). false: the border is not looked at.
  bool lose_at_border = true;
  double border_margin_px = 0.0;       // [0, 100]
  // A box the PHOG check would lose, while the tracker vouches for it (a PSR that passes
  // psr_loss_threshold > 0, and the confidence cue), is tried at this factor and its inverse about
  // its centre; when one passes the check, the tracker takes that size (Tracker::rescale) and the
  // target is kept. The false alarm it undoes is a box whose scale lags the target's (the PHOG of
  // part of the target, or of too much background). Only trackers that can rescale (our KCF);
  // 1 = off. [1, 2]. (docs/vision.md, "The PHOG scale check")
  double phog_rescale_factor = 1.15;
  // When the tracker's own cues doubt a tracked box (the PSR below psr_loss_threshold, or the
  // confidence below confidence_drop_ratio x its mean: a target covered for a moment), the tracker
  // holds (Tracker::hold): it drops the frame's estimate and learning and coasts at its predicted
  // motion, for at most this many frames in a row; after them its estimate is taken again. Without
  // a detector, and off the image border, the held box is the frame's tracked box; with one, or at
  // the border (the border rule), the frame is lost and searched as before, the tracker held. While
  // a textured target is searched for, the tracker is held as long as its cues doubt it. Only
  // trackers that can hold (our KCF); 0 = off. [0, 1000] (docs/vision.md, "The occlusion hold")
  int hold_frames = 8;
  // A textureless target (no detector) lost by its tracker is searched for over the whole frame by
  // its colours (learnt from the ROI against the rest of the frame): the box of the last tracked
  // size whose mean colour likelihood most exceeds its surround's, when that contrast is at least
  // colour_min_ratio x the ROI's own and its PHOG passes the check, restarts the tracker (mode
  // detect). false: such a target is found again only by its tracker. (docs/vision.md, "The
  // colour search")
  bool colour_search = true;
  double colour_min_ratio = 0.5;  // (0, 1]
  int redetect_interval_frames = 150;  // forced detection every N tracked frames (drift); 0 = off, [0, 1e6]
  // While searching, the tracker keeps running; when its box passes the loss checks again and the
  // detector has not found the target, tracking resumes from it.
  bool reacquire_by_tracker = true;
  // A due periodic re-detection is not run by finish_frame() but handed out as a RedetectionJob
  // (take_redetection()), for a caller with a thread to spare: it runs the job elsewhere and gives
  // the result back with finish_redetection(). It takes a SIFT search of the whole frame (tens of
  // ms at 640x480), which would otherwise delay the next frame. The tracker keeps a second
  // detector with the same model for the jobs.
  bool hand_out_redetections = false;

  // Throws std::invalid_argument naming the bad key ("dat.phog_loss_threshold", ...).
  void validate(std::string_view prefix = "dat") const;
};

// One frame's outcome: what the pipeline publishes as TrackState.
struct TrackFrame {
  TrackMode mode = TrackMode::lost;
  Quad corners{};              // TL, TR, BR, BL; from the homography when mode == detect
  cv::Rect2d box;              // minimal upright box of the corners, clipped to the frame
  cv::Size image_size;
  int inliers = 0;             // of the detection run on this frame (0 if none ran)
  int matches = 0;
  float phog_distance = std::numeric_limits<float>::quiet_NaN();       // when a tracked box was checked
  float tracker_confidence = std::numeric_limits<float>::quiet_NaN();  // when the tracker gives one
  float tracker_psr = std::numeric_limits<float>::quiet_NaN();         // when the tracker gives one
  double processing_time_ms = 0.0;
  bool detection_ran = false;  // the detector ran on this frame (found or not)
  std::string note;            // why lost / what changed, for logs; empty on a plain tracked frame

  [[nodiscard]] bool has_target() const { return mode != TrackMode::lost; }
};

// What finish_frame() did after a frame's result.
struct FrameFollowUp {
  bool learned = false;        // the tracker learnt from the frame
  bool detection_ran = false;  // a periodic re-detection ran on the frame
  bool corrected = false;      // ... found the target and restarted the tracker at the detected box
  int inliers = 0;
  double processing_time_ms = 0.0;
  std::string note;            // the re-detection's outcome; empty when none ran
};

// A periodic re-detection handed out by the tracker (TargetTrackerConfig::hand_out_redetections).
// run() may be called on any thread: it uses only the job's frame and a detector the job shares
// with no other caller (the tracker builds a new one when its model changes meanwhile).
class RedetectionJob {
 public:
  [[nodiscard]] Result<DetectionResult> run() const { return detector_->detect(frame_); }
  [[nodiscard]] const cv::Mat& frame() const { return frame_; }

 private:
  friend class TargetTracker;
  cv::Mat frame_;
  std::shared_ptr<Detector> detector_;
  std::uint64_t generation_ = 0;  // the tracker's model generation it was made for
};

class TargetTracker {
 public:
  explicit TargetTracker(TargetTrackerConfig config = {});  // validates: throws std::invalid_argument
  TargetTracker(const TargetTracker&) = delete;
  TargetTracker& operator=(const TargetTracker&) = delete;
  TargetTracker(TargetTracker&&) noexcept;
  TargetTracker& operator=(TargetTracker&&) noexcept;
  ~TargetTracker();

  // The operator's ROI on `frame`: builds the model and starts tracking at the ROI (this frame's
  // result is returned). An error for an unusable frame or ROI; the previous target is kept then.
  // A textureless ROI is accepted for tracking, but the result's note says it cannot be
  // re-detected, and model_quality().textured is false.
  Result<TrackFrame> start(const cv::Mat& frame, const cv::Rect2d& roi);

  // The next frame. Never throws; an unusable frame gives mode lost with the reason in note and
  // leaves the state as it was.
  TrackFrame process(const cv::Mat& frame);

  // The rest of the last processed frame's work (see above); nothing to do gives a default value.
  // The frame given to process() must stay unchanged until then (it is kept by reference).
  FrameFollowUp finish_frame();
  [[nodiscard]] bool frame_pending() const { return pending_frame_.has_value(); }

  // With hand_out_redetections: the re-detection finish_frame() left for the caller, if one is
  // due. Until its result is given back, no other is handed out.
  std::optional<RedetectionJob> take_redetection();
  // The job's result: applied as finish_frame() would have on the job's frame (the tracker is
  // restarted at the detected box when it was found and passes the checks), unless the target
  // or its model changed since the job was made, or the track was lost meanwhile (then dropped,
  // with a note).
  FrameFollowUp finish_redetection(const RedetectionJob& job, const Result<DetectionResult>& detection);

  // Appearance update (servoing asks for it when the image error is small): the model is rebuilt
  // from `roi` on `frame`; the tracker keeps running. Refused (old model kept) when the new ROI is
  // unusable or textureless while the current model is textured, and while the tracker's cues
  // doubt its box (the tracker holds: the target is likely covered, and its box shows the cover).
  Status update_model(const cv::Mat& frame, const cv::Rect2d& roi);

  void reset();
  [[nodiscard]] bool started() const { return model_ != nullptr; }
  [[nodiscard]] bool tracking() const { return state_ == State::tracking; }
  [[nodiscard]] const TargetModel* model() const { return model_.get(); }
  [[nodiscard]] ModelQuality model_quality() const { return model_ ? model_->quality : ModelQuality{}; }
  [[nodiscard]] const TargetTrackerConfig& config() const { return config_; }

 private:
  enum class State { idle, tracking, searching };
  TrackFrame step(const cv::Mat& frame, TrackFrame result);
  // Why the tracked `update` is lost, or nullopt when it is kept. `rescale`: the factor the
  // tracker's box is to be scaled by to be kept (1: as it is; phog_rescale_factor).
  std::optional<std::string> loss_cause(const cv::Mat& frame, const TrackerUpdate& update, TrackFrame& result,
                                        double& rescale) const;
  // The PHOG distance of `box` in `frame` to the model (the levels the box's size allows); of the
  // target seen upright when the tracker gives it `turned` (the patch resampled into its axes).
  [[nodiscard]] Result<double> phog_distance(const cv::Mat& frame, const cv::Rect2d& box,
                                             const std::optional<OrientedBox>& turned = std::nullopt) const;
  // Why the tracker's own cues (PSR, confidence against its mean) doubt its box; nothing when
  // they do not, or when it gives none (NaN never fires).
  [[nodiscard]] std::optional<std::string> tracker_doubt(const TrackerUpdate& update) const;
  bool adopt_detection(const cv::Mat& frame, const DetectionResult& detection, TrackFrame& result);
  // Restarts the tracker at `box` (a detection's, or the colour search's), or at `turned` (a
  // detection's corners) when given (Tracker::init): mode detect, or lost when the tracker refuses
  // it (note). True when restarted.
  bool restart_at(const cv::Mat& frame, const cv::Rect2d& box, TrackFrame& result,
                  const std::optional<OrientedBox>& turned = std::nullopt);
  // The colour search of a lost textureless target (colour_search): moves the tracker (or restarts
  // it) to a candidate that passes, else says why not in the note. `tracker_box`: where the
  // tracker is on this frame, if anywhere.
  void search_by_colour(const cv::Mat& frame, const std::optional<cv::Rect2d>& tracker_box, TrackFrame& result);
  // The size the colour search looks for: that of a verified box off the border.
  void remember_size(const cv::Rect2d& box);
  // A colour candidate overlapping the tracker's box this much is where the tracker already is.
  static constexpr double kColourAgreesIou = 0.3;
  // A periodic re-detection's result on `frame` into `out` (restart the tracker when found).
  void apply_redetection(const cv::Mat& frame, const Result<DetectionResult>& detection, FrameFollowUp& out);
  void update_confidence_mean(float confidence);
  [[nodiscard]] int phog_levels_for(const cv::Rect2d& box) const;  // pyramid levels the PHOG check uses

  struct PendingFrame {
    cv::Mat frame;
    bool redetect = false;
  };

  TargetTrackerConfig config_;
  std::unique_ptr<TargetModel> model_;
  Detector detector_;
  std::shared_ptr<Detector> job_detector_;  // hand_out_redetections: the jobs' detector, same model
  std::uint64_t generation_ = 0;            // changes with the target and its model
  std::optional<RedetectionJob> ready_job_;  // made by finish_frame, not yet taken
  bool job_out_ = false;                     // taken, result not yet given back
  std::unique_ptr<Tracker> tracker_;
  std::unique_ptr<detail::ColourSearch> colour_;  // a textureless target's colours (colour_search)
  cv::Size2d last_size_;                          // of the last verified box: the colour search's size
  State state_ = State::idle;
  cv::Size frame_size_;
  int frames_since_detection_ = 0;
  int held_frames_ = 0;  // consecutive frames the tracker has held (hold_frames)
  std::optional<PendingFrame> pending_frame_;  // processed, not yet finished
  double confidence_mean_ = std::numeric_limits<double>::quiet_NaN();  // over verified tracked frames
};

}  // namespace superion::vision
