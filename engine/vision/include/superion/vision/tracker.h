#pragma once
// The tracker interface DAT drives: init(frame, box), then update(frame) -> {box, confidence, ok}
// on every following frame. The base class validates the input once for every implementation
// (usable frame, box inside it, same frame size as at init) and turns exceptions of the
// underlying library into error values, so an implementation only writes the algorithm.
#include <opencv2/core.hpp>

#include <functional>
#include <limits>
#include <optional>
#include <string_view>

#include "superion/common/result.h"
#include "superion/vision/quad.h"

namespace superion::vision {

// Smallest box side a tracker accepts at init, pixels.
inline constexpr double kMinTrackedSidePx = 4.0;

struct TrackerUpdate {
  cv::Rect2d box;  // frame pixels, clipped to the frame
  // The tracker's own score for this frame, higher is surer (e.g. a correlation peak); NaN when
  // the tracker exposes none.
  float confidence = std::numeric_limits<float>::quiet_NaN();
  // Peak-to-sidelobe ratio of a correlation tracker's response (Bolme et al., CVPR 2010): how much
  // the peak stands out of the rest of the response; NaN when the tracker has none.
  float psr = std::numeric_limits<float>::quiet_NaN();
  bool ok = false;  // false: the tracker itself reports the target lost
};

class Tracker {
 public:
  Tracker() = default;
  virtual ~Tracker() = default;
  Tracker(const Tracker&) = delete;
  Tracker& operator=(const Tracker&) = delete;

  [[nodiscard]] virtual std::string_view name() const = 0;

  // Starts tracking `box` (clipped to the frame; at least kMinTrackedSidePx a side). An error for an
  // unusable frame or box; the tracker is then uninitialised.
  Status init(const cv::Mat& frame, const cv::Rect2d& box);
  // Starts tracking a target turned in the image plane (a detection's corners: oriented_box()),
  // when the tracker estimates the rotation (rotates()): its angle starts at the box's. Any other
  // tracker, or an unturned box, starts on the box's upright bounding box. An error for an
  // unusable frame or box (not finite, a side below kMinTrackedSidePx, or less than that inside
  // the frame).
  Status init(const cv::Mat& frame, const OrientedBox& box);
  // Whether the tracker estimates the target's in-plane rotation (our KCF with its rotation filter).
  [[nodiscard]] virtual bool rotates() const { return false; }

  // The target in the next frame, and the model learnt from it: estimate(frame) then learn().
  // An error when not initialised, for an unusable frame, or when the frame size differs from
  // init's (re-initialise after a size change).
  Result<TrackerUpdate> update(const cv::Mat& frame);

  // The two halves of update(), for a caller that acts on the box before the model learns (the
  // engine publishes the velocity command in between: the learning is off the frame's path).
  // estimate() learns a frame still pending first, so a skipped learn() is never lost. The
  // frame's pixels must stay unchanged until learn() or the next estimate() (the tracker keeps a
  // reference, not a copy). A tracker that cannot split does all the work in estimate().
  Result<TrackerUpdate> estimate(const cv::Mat& frame);
  Status learn();
  [[nodiscard]] bool learning_pending() const { return learning_pending_; }

  void reset();
  [[nodiscard]] bool initialized() const { return initialized_; }

  // Whether rescale() can change this tracker's box (our KCF with its scale filter).
  [[nodiscard]] virtual bool rescalable() const { return false; }
  // Scales the last estimate's box by `factor` about its centre before the model learns from the
  // frame (between estimate() and learn()), within the tracker's own size bounds: the box it then
  // tracks and learns, clipped to the frame. nullopt (and nothing changes) when the tracker is not
  // rescalable, no learning is pending, or the factor is not a positive finite number.
  std::optional<cv::Rect2d> rescale(double factor);
  // Undoes the last estimate (between estimate() and learn()), for a frame on which the target is
  // hidden: the tracker goes back to the box it had before that frame, moved on by its predicted
  // motion if `coast` and it predicts one (our KCF's motion_prediction), and the pending learning
  // is dropped. The box held (clipped to the frame), or nullopt (and nothing changes) when the
  // tracker cannot (holdable() false) or no learning is pending.
  [[nodiscard]] virtual bool holdable() const { return false; }
  std::optional<cv::Rect2d> hold(bool coast = true);
  // Moves the tracker to look for the target in `box` (frame px) on the next frame, when a search
  // of another kind (DAT's colour search) found it elsewhere: the last estimate and its learning
  // are dropped if pending, as by hold(), the model is kept, the size becomes the box's (within the
  // tracker's own bounds) and the predicted motion is cleared. The box there (clipped), or nullopt
  // (and nothing changes) when the tracker cannot (holdable() false), is not initialised or `box`
  // is not finite and positive.
  std::optional<cv::Rect2d> relocate(const cv::Rect2d& box);
  // The target as a turned box, for a tracker that estimates the in-plane rotation (our KCF with
  // its rotation filter): where it is now (after the last estimate, hold, rescale or relocate),
  // unclipped; its bounding box is the update's box before clipping. nullopt for a tracker that
  // does not, or when not initialised.
  [[nodiscard]] std::optional<OrientedBox> oriented() const {
    return initialized_ ? do_oriented() : std::nullopt;
  }

 protected:
  enum class Input { gray8, bgr8 };
  // The frame format do_init / do_update receive.
  [[nodiscard]] virtual Input input() const = 0;
  // May throw cv::Exception; the base class turns it into an error.
  virtual void do_init(const cv::Mat& frame, const cv::Rect2d& box) = 0;
  // init()'s work for a turned box (called only when rotates()).
  virtual void do_init_turned(const cv::Mat& /*frame*/, const OrientedBox& /*box*/) {}
  // The estimate for the frame. A tracker that splits its learning off keeps what do_learn needs
  // (the prepared frame, a reference) and returns true from splits_learning().
  virtual TrackerUpdate do_update(const cv::Mat& frame) = 0;
  [[nodiscard]] virtual bool splits_learning() const { return false; }
  virtual void do_learn() {}
  // rescale()'s work: the new box (frame px, not yet clipped). Called only when rescalable().
  virtual cv::Rect2d do_rescale(double /*factor*/) { return {}; }
  // hold()'s work: the state before the last estimate, and the box of it (frame px).
  virtual cv::Rect2d do_hold(bool /*coast*/) { return {}; }
  // relocate()'s work: the state before the last estimate, at `box` (its centre inside the frame);
  // the box of it (frame px).
  virtual cv::Rect2d do_relocate(const cv::Rect2d& /*box*/) { return {}; }
  [[nodiscard]] virtual std::optional<OrientedBox> do_oriented() const { return std::nullopt; }
  virtual void do_reset() = 0;

 private:
  Result<cv::Mat> prepare(const cv::Mat& frame) const;
  // The end of both inits: `work` on the prepared frame, an init failure turned into an error.
  Status start(const cv::Mat& image, const std::function<void()>& work);
  bool initialized_ = false;
  bool learning_pending_ = false;
  cv::Size frame_size_;
};

}  // namespace superion::vision
