#pragma once
// The OTB robustness protocols of `superion-eval track` (Wu, Lim, Yang, CVPR 2013) and the degraded
// copies of a sequence made in memory:
//   TRE  temporal robustness: runs starting at 0, 10 %, ..., 70 % of the scored frames, each to the
//        end, initialised from the ground truth at its start frame;
//   SRE  spatial robustness: the first box shifted by +-10 % of its width and height and scaled by
//        0.9 or 1.1 about its centre (every combination: 8 runs);
//   degrade  noise, blur, dark, jpeg, half, double, gray, occlude (see degrade_names()), applied to
//        every frame after decoding; "half" and "double" also scale the ground truth ("double"
//        stands in for a camera of higher resolution and a larger target). Two more kinds change the
//        order of the frames instead of their pixels: reverse and fast. They stand in for
//        sequences not seen: played backwards, the tracker starts on another view of the target
//        and meets each change the other way round; fast doubles every motion between frames.
//        "edge" cuts every frame to a window fitted to the sequence (fit()), so that the target
//        reaches the view's edge and half of it leaves the view (OTB's out-of-view); "zoom" zooms
//        in steadily over the sequence, so that the target grows up to twice its size (OTB's scale
//        variation); "rotate" turns the view steadily, up to 90 degrees (OTB's in-plane rotation;
//        a down-looking camera on a yawing vehicle); "spin" turns it a full turn about the target,
//        "roll" the same turn within the middle third of the copy.
#include <opencv2/core.hpp>

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "superion/common/result.h"

namespace superion::eval {

using Truth = std::vector<std::optional<cv::Rect2d>>;

// Start frames of the TRE runs over frames [first, first + frames): for k = 0 .. runs-1 the frame
// first + floor(k * frames / 10), moved on to the next frame with a ground-truth box when that one
// has none. Runs whose start would fall at or beyond the end are left out, and so are duplicates.
// The first start is `first` itself (when it has a box), i.e. TRE's first run is the plain run.
std::vector<std::size_t> tre_start_frames(const Truth& truth, std::size_t first, std::size_t frames, int runs = 8);

struct SrePerturbation {
  double dx = 0.0;     // shift, fraction of the box width (+ = right)
  double dy = 0.0;     // shift, fraction of the box height (+ = down)
  double scale = 1.0;  // width and height factor, about the shifted centre
};

// The 8 SRE runs: dx, dy in {-0.1, +0.1}, scale in {0.9, 1.1}.
std::vector<SrePerturbation> sre_perturbations();
cv::Rect2d perturb(const cv::Rect2d& box, const SrePerturbation& p);

// A chain of degradations ("noise", "half,noise", ...), applied left to right.
class Degradation {
 public:
  // An error naming the known kinds for an unknown one. An empty spec is "none".
  static Result<Degradation> parse(std::string_view spec);

  [[nodiscard]] bool empty() const { return kinds_.empty(); }
  // Fits what depends on the whole sequence, before any other call when the chain has "edge" or
  // "zoom". `played` is the ground truth in the order the copy plays its frames (order()), in the
  // coordinates of the original frames, of size `original`; its first box is where the copy starts.
  // - edge: of the four sides, the one the target travels furthest towards from its start box (in
  //   box sizes) is cut through the centre of the box that gets furthest, or along the start box
  //   when that is nearer: the target reaches the edge and up to half of it leaves the view, but
  //   the first box stays whole.
  // - zoom: played frame k of n is a crop of s_k = 1 - (1 - s_end) k / (n - 1) times the frame's
  //   size, about the middle of the range of the truth's centres (moved inside the frame), scaled
  //   back to the frame's size: the target grows steadily, by 1 / s_end at the last frame. s_end is
  //   the smallest of 0.5, 0.51, ..., 1 that keeps every box wholly in its crop.
  // - rotate: played frame k of n is turned by a_k = a_end k / (n - 1) clockwise on screen about
  //   the middle of the range of the truth's centres, the frame's size kept (outside it the
  //   border is replicated); the truth is the upright bounding box of the turned box, as OTB marks
  //   a turned target. a_end is the largest of 90, 89, ..., 10 degrees that keeps every box's
  //   centre in view and at least half of its bounding box; 10 when none does.
  // - spin: as rotate, but a full turn (a_end = 360 degrees) about each frame's own point, the
  //   centre of its truth box (of the last box before it, for a frame without one): the target
  //   stays where it is and turns over, as a rolling target does (OTB's MotorRolling kind).
  // - roll: as spin, but the full turn over the middle third of the copy, upright before it and
  //   after: a fast turn that starts and stops at once (3 turns per copy's length: 9 degrees a
  //   frame on a sequence of 120 frames).
  // An error when `played` has no box.
  Status fit(const Truth& played, const cv::Size& original);
  [[nodiscard]] std::string spec() const;  // "noise,half"; "" when empty
  // The degraded copy of frame `index` of the copy (the noise is seeded by the index, so every run
  // over a sequence sees the same noise). For "occlude": `truth` is the frame's ground truth in
  // the original frame's coordinates (without one nothing is covered) and `since_start` the
  // frame's place in its run, 0 at the tracker's first frame, which is never covered.
  [[nodiscard]] cv::Mat apply(const cv::Mat& frame, std::size_t index,
                              const std::optional<cv::Rect2d>& truth = std::nullopt,
                              std::size_t since_start = 0) const;
  // The ground truth of played frame `index`, of `original` size, in the degraded frame's
  // coordinates (nullopt when nothing of it is in view).
  [[nodiscard]] std::optional<cv::Rect2d> box(const std::optional<cv::Rect2d>& box, const cv::Size& original,
                                              std::size_t index = 0) const;
  [[nodiscard]] cv::Size size(const cv::Size& original) const;
  // The frames of a sequence of `count` in the order the copy plays them (indices into the
  // original): 0, 1, ..., count-1 unless the chain has "reverse" or "fast", applied left to right.
  [[nodiscard]] std::vector<std::size_t> order(std::size_t count) const;

  // A fitted rotate or spin.
  struct Turn {
    cv::Point2d about;  // the fixed point (pixel-centre coordinates of the frame the turn sees)
    double end = 0.0;   // a_end, radians
    std::size_t first = 0, last = 0;  // the played frames the turn starts and ends on (0 and n - 1 but roll's)
    std::vector<cv::Point2d> centres;  // spin: each played frame's own fixed point
  };

 private:
  std::vector<std::string> kinds_;
  struct Zoom {
    cv::Point2d about;   // the fixed point, in the coordinates the zoom sees
    double end = 1.0;    // s_end
    std::size_t frames = 1;
  };
  std::vector<cv::Rect> windows_;  // of each "edge", in chain order (fit())
  std::vector<Zoom> zooms_;        // of each "zoom", in chain order (fit())
  std::vector<Turn> turns_;        // of each "rotate", "spin" and "roll", in chain order (fit())
  [[nodiscard]] const cv::Rect& window(std::size_t edge) const;
  [[nodiscard]] const Zoom& zoom(std::size_t k) const;
  [[nodiscard]] const Turn& turn(std::size_t k) const;
};

// noise (gaussian, sigma 10 grey levels), blur (gaussian 5x5), dark (x0.5 brightness), jpeg
// (re-encoded at quality 20), half (half resolution, area averaging, ground truth scaled), double
// (twice the resolution, bilinear, ground truth scaled), gray (the grey level in
// every channel; a grey frame is left as it is), occlude (frames 20-27 of every 40 of a run, counted
// from the tracker's first frame, have the ground-truth box, grown by 20 %, covered by a seeded grey
// texture: a full occlusion of 8 frames, scored as usual; every run starts on a clear view);
// reverse (the last frame first, so the tracker starts from the last box) and fast (every second
// frame, from the first), which leave the pixels alone; edge (every frame cut to the window fit()
// chose, the ground truth shifted into it and cut to it); zoom (a steady zoom into the frame, up to
// 2x at the last frame, the target kept in view; the ground truth scaled with it); rotate (a steady
// turn of the view, up to 90 degrees at the last frame; the ground truth the turned box's upright
// bounding box); spin (a steady full turn of the view about the target).
std::vector<std::string> degrade_names();
// Whether `kind` reorders the frames (reverse, fast) rather than changing each one.
bool reorders_frames(std::string_view kind);

}  // namespace superion::eval
