#include "superion/vision/tracker.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "superion/vision/frame.h"
#include "superion/vision/quad.h"

namespace superion::vision {
namespace {

std::string size_text(const cv::Size& s) { return std::to_string(s.width) + "x" + std::to_string(s.height); }

bool finite(const cv::Rect2d& r) {
  return std::isfinite(r.x) && std::isfinite(r.y) && std::isfinite(r.width) && std::isfinite(r.height);
}

// A box a tracker changed outside its estimate (rescale, hold, relocate), clipped to the frame; nothing
// when it is not finite.
std::optional<cv::Rect2d> clipped_or_none(const cv::Rect2d& box, const cv::Size& frame) {
  return finite(box) ? std::optional<cv::Rect2d>{clip_to_image(box, frame)} : std::nullopt;
}

}  // namespace

Result<cv::Mat> Tracker::prepare(const cv::Mat& frame) const {
  return input() == Input::gray8 ? to_gray8(frame) : to_bgr8(frame);
}

Status Tracker::init(const cv::Mat& frame, const cv::Rect2d& box) {
  reset();
  const Result<cv::Mat> image = prepare(frame);
  if (!image) return Status::error(std::string{name()} + ": " + image.error());
  if (!finite(box)) return Status::error(std::string{name()} + ": box has non-finite coordinates");
  const cv::Rect2d clipped = clip_to_image(box, image.value().size());
  if (clipped.width < kMinTrackedSidePx || clipped.height < kMinTrackedSidePx) {
    return Status::error(std::string{name()} + ": box inside the frame is smaller than 4x4 pixels");
  }
  return start(image.value(), [&] { do_init(image.value(), clipped); });
}

Status Tracker::init(const cv::Mat& frame, const OrientedBox& box) {
  const Quad corners = box_corners(box);
  if (!rotates() || box.angle == 0.0) return init(frame, bounding_box(corners));
  reset();
  const Result<cv::Mat> image = prepare(frame);
  if (!image) return Status::error(std::string{name()} + ": " + image.error());
  if (!std::isfinite(box.angle) || !finite(cv::Rect2d{box.centre, box.size})) {
    return Status::error(std::string{name()} + ": turned box has non-finite values");
  }
  const cv::Rect2d inside = clip_to_image(bounding_box(corners), image.value().size());
  if (box.size.width < kMinTrackedSidePx || box.size.height < kMinTrackedSidePx || inside.width < kMinTrackedSidePx ||
      inside.height < kMinTrackedSidePx) {
    return Status::error(std::string{name()} + ": turned box (or its part inside the frame) is smaller than 4x4 pixels");
  }
  return start(image.value(), [&] { do_init_turned(image.value(), box); });
}

Status Tracker::start(const cv::Mat& image, const std::function<void()>& work) {
  try {
    work();
  } catch (const cv::Exception& e) {
    do_reset();
    return Status::error(std::string{name()} + ": init failed: " + e.what());
  }
  initialized_ = true;
  frame_size_ = image.size();
  return Status::ok();
}

Result<TrackerUpdate> Tracker::update(const cv::Mat& frame) {
  Result<TrackerUpdate> result = estimate(frame);
  if (!result) return result;
  if (Status s = learn(); !s) return Result<TrackerUpdate>::error(s.message());
  return result;
}

Status Tracker::learn() {
  if (!learning_pending_) return Status::ok();
  learning_pending_ = false;
  try {
    do_learn();
  } catch (const cv::Exception& e) {
    reset();
    return Status::error(std::string{name()} + ": learning failed: " + e.what());
  }
  return Status::ok();
}

std::optional<cv::Rect2d> Tracker::rescale(double factor) {
  if (!rescalable() || !learning_pending_ || !std::isfinite(factor) || !(factor > 0.0)) return std::nullopt;
  return clipped_or_none(do_rescale(factor), frame_size_);
}

std::optional<cv::Rect2d> Tracker::hold(bool coast) {
  if (!holdable() || !learning_pending_) return std::nullopt;
  learning_pending_ = false;
  return clipped_or_none(do_hold(coast), frame_size_);
}

std::optional<cv::Rect2d> Tracker::relocate(const cv::Rect2d& box) {
  if (!holdable() || !initialized_ || !finite(box) || !(box.width > 0.0) || !(box.height > 0.0)) return std::nullopt;
  learning_pending_ = false;
  // The box's centre inside the frame (on a pixel's centre at the edge), its size kept.
  const double cx = std::clamp(box.x + 0.5 * box.width, 0.5, frame_size_.width - 0.5);
  const double cy = std::clamp(box.y + 0.5 * box.height, 0.5, frame_size_.height - 0.5);
  return clipped_or_none(do_relocate({cx - 0.5 * box.width, cy - 0.5 * box.height, box.width, box.height}), frame_size_);
}

Result<TrackerUpdate> Tracker::estimate(const cv::Mat& frame) {
  if (Status s = learn(); !s) return Result<TrackerUpdate>::error(s.message());
  if (!initialized_) return Result<TrackerUpdate>::error(std::string{name()} + ": not initialised");
  const Result<cv::Mat> image = prepare(frame);
  if (!image) return Result<TrackerUpdate>::error(std::string{name()} + ": " + image.error());
  if (image.value().size() != frame_size_) {
    return Result<TrackerUpdate>::error(std::string{name()} + ": frame size changed from " + size_text(frame_size_) +
                                        " to " + size_text(image.value().size()) + "; re-initialise");
  }
  TrackerUpdate result;
  try {
    result = do_update(image.value());
    learning_pending_ = splits_learning();
  } catch (const cv::Exception& e) {
    reset();
    return Result<TrackerUpdate>::error(std::string{name()} + ": update failed: " + e.what());
  }
  result.box = finite(result.box) ? clip_to_image(result.box, frame_size_) : cv::Rect2d{};
  if (!(result.box.area() > 0.0)) result.ok = false;  // the box left the frame
  return result;
}

void Tracker::reset() {
  if (initialized_) do_reset();
  initialized_ = false;
  learning_pending_ = false;
  frame_size_ = {};
}

}  // namespace superion::vision
