#pragma once
// Our KCF: kernelized correlation filter on fHOG features (Henriques, Caseiro, Martins, Batista,
// "High-Speed Tracking with Kernelized Correlation Filters", TPAMI 2015) with a DSST scale filter
// (Danelljan, Häger, Shahbaz Khan, Felsberg, "Accurate Scale Estimation for Robust Visual
// Tracking", BMVC 2014). Every update reports the response peak as its confidence and the
// peak-to-sidelobe ratio (TrackerUpdate::psr), which DAT uses as a loss cue. Optionally merged with
// Staple's colour-histogram score (Bertinetto et al., CVPR 2016) for the translation; the confidence
// and the PSR are then the correlation response's, at the merged peak. The translation filter is
// KCF's kernelized one or, as an option, a background-aware one (Kiani Galoogahi, Fagg, Lucey,
// "Learning Background-Aware Correlation Filters for Visual Tracking", ICCV 2017).
#include <memory>
#include <string_view>

#include "superion/vision/tracker.h"

namespace superion::vision {

// DSST's one-dimensional scale filter; defaults are the paper's.
struct ScaleFilterConfig {
  bool enabled = true;               // false: fixed box size (plain KCF)
  int number_of_scales = 33;         // S, odd, [1, 65]
  double scale_step = 1.02;          // a: the scales are a^n, n = -(S-1)/2 .. (S-1)/2, (1, 1.5]
  // fDSST (Danelljan et al., TPAMI 2017, sec. 4.2): only this many scales are sampled, spread over
  // the same range (step a^(S/S_s)), and the response is interpolated to the S scales by its
  // Fourier series. Odd, [1, S]; = S (default): plain DSST, every scale sampled. (17, fDSST's value,
  // halves the scale filter's cost but lost accuracy on our Bag sequence; docs/vision.md.)
  int sampled_scales = 33;
  // The scale between two steps of a: the vertex of the parabola through the response's peak and
  // its neighbours (DSST takes the best step itself). A servo on the box's size then sees it change
  // smoothly instead of by 2 % jumps (docs/vision.md).
  bool refine_peak = true;
  double sigma_factor = 0.25;        // label std = sigma_factor * sqrt(S) scale steps, (0, 10]
  double lambda = 0.01;              // regularisation, (0, 1]
  double learning_rate = 0.025;      // model interpolation factor, (0, 1]
  // Every scale sample is resampled to the target's aspect and an area of model_area_fraction x the
  // target's area, clamped to [model_area_px, max_model_area_px]: a large target's scale is judged on
  // more detail than DSST's fixed 512 px, a small one's is not enlarged beyond it. The defaults
  // (max = min = 512) are DSST's fixed area; bacf_config() raises the maximum to 3072 px with a
  // fraction of 0.16 (docs/vision.md).
  double model_area_px = 512.0;      // [64, 4096]
  double max_model_area_px = 512.0;  // [model_area_px, 16384]
  double model_area_fraction = 0.25;  // (0, 1]; 0.25: half the target's resolution on each axis
  double min_scale = 0.1;            // bounds of the box size relative to the initial box, (0, 1]
  double max_scale = 10.0;           // [1, 100]

  void validate(std::string_view prefix = "scale") const;
};

// The target's in-plane rotation: the scale filter's one-dimensional correlation filter over turns
// of the target box instead of scales (about the current angle, at the current scale; fHOG only),
// run after the scale: `sampled_angles` turns sampled evenly over the range of `number_of_angles`
// turns step_deg apart, the response interpolated to every one of these (fDSST's interpolation,
// as scale.sampled_scales) and its peak refined below a step.
// Every sample of the tracker (translation, scale, colour) is then taken in the turned target's
// axes, and the tracker reports the turned box (Tracker::oriented()): the servo sees the corners
// turn, and the upright box is that of the ellipse inscribed in them. A camera looking down from a
// vehicle that yaws sees exactly this. Off by default for the trackers alone; on in DAT
// (dat_tracker_options(), with small turns taken in part; docs/vision.md, "The rotation filter on
// in DAT").
struct RotationFilterConfig {
  bool enabled = false;
  // The range: +-(number_of_angles - 1) / 2 x step_deg about the current angle (+-28 degrees).
  // The filter finds a turn between two frames only in about the inner third of its range (the Hann
  // window over the samples pulls the peak to the middle): 17 turns 2 degrees apart (+-16) caught
  // a turn starting at once at 3 degrees a frame, not at 5; 29 catch 9 (docs/vision.md, "A turn
  // that starts at once"). 15 samples over it cost what 17 over +-16 did.
  int number_of_angles = 29;     // odd, [3, 65]
  int sampled_angles = 15;       // odd, [3, number_of_angles]
  double step_deg = 2.0;         // (0, 10]
  double max_angle_deg = 180.0;  // the angle is kept within +-this, (0, 180]; at 180 it wraps (a full turn)
  // Label std = sigma_factor * sqrt(number_of_angles) steps: 3.9 degrees, one sample's spacing. With
  // DSST's 0.25 (2.7 degrees) the label is narrower than the samples are apart, and the
  // interpolated response is coarse: the demo's servo settled at 2.0 px RMS instead of 1.3-1.5
  // (docs/vision.md, "A turn that starts at once"). (0, 10]
  double sigma_factor = 0.36;
  double lambda = 0.01;          // (0, 1]
  double learning_rate = 0.025;  // (0, 1]
  // The share of the response from the first frame's model, never updated, beside the adaptive
  // one: without it a slow turn is learnt into the adaptive model and the angle lags behind it,
  // and on a deforming target the angle wanders. [0, 1]
  double anchor_weight = 0.5;
  // Turns well below this are taken only in part: the tracker samples and reports the target turned
  // by t(a) = a * (1 - exp(-(a / small_turn)^2)) of the filter's estimate a, which is a beyond about
  // twice small_turn and a^3 / small_turn^2 near 0. The filter itself goes on estimating a from its
  // own samples, so a real turn builds up and comes through; the few degrees that the estimate
  // wanders on a deforming upright target turn nothing. 0 takes every turn as estimated, as a
  // servo holding its heading needs (the engine's configurations); DAT takes 15
  // (dat_tracker_options(); docs/vision.md, "The rotation filter on in DAT"). Degrees, [0, 90].
  double small_turn_deg = 0.0;
  // Constant turn-rate prediction, as motion_prediction is for the position: the filter samples a
  // new frame about the last angle plus prediction x the turn per frame (each frame's turn averaged
  // with rate velocity_rate). Its 1-D correlation finds only part of a turn between two frames
  // when the target's features change little with the angle (a thin or plain target), and a turn of
  // 2-3 degrees a frame was then not followed at all (docs/vision.md, "A turn predicted"); with the
  // prediction it has only the change of the turn rate to find. 0: off. [0, 1]
  double prediction = 1.0;
  double velocity_rate = 0.1;  // (0, 1]
  // The turn search: the filter follows a turn from frame to frame within its range, and a turn it
  // fell behind (a roll faster than it caught at its start) leaves the angle wrong for good, its
  // adaptive model and the translation filter's learning the view in the wrong axes. So on every
  // frame the target at the estimated angle is compared with its first view (the correlation of
  // their fHOG vectors); when that similarity falls below search_gate x its running mean, the view
  // is compared at every turn search_step_deg apart over the whole circle, and the angle jumps to
  // the best turn when it beats the current angle by search_margin and reaches search_accept x the
  // running mean (docs/vision.md, "A turn lost and found"). One view a frame, and the whole circle
  // only when the gate opens. 0: off. Degrees, 0 or [10, 90].
  double search_step_deg = 30.0;
  double search_gate = 0.75;    // (0, 1]
  double search_margin = 0.1;   // [0, 1]
  double search_accept = 0.9;   // [0, 1]

  void validate(std::string_view prefix = "rotation") const;
};

// Staple's colour model (Bertinetto et al., CVPR 2016): foreground / background colour histograms
// learnt from the target box and the ring around it, whose per-pixel foreground likelihood, averaged
// over a box of the target's size at every translation, is merged with the correlation response:
// (1 - merge_factor) * CF + merge_factor * histogram score; the peak of the sum gives the
// translation. Defaults are the paper's except merge_factor (paper 0.3, for its linear DCF; with our
// Gaussian-kernel KCF 0.3 lost accuracy, 0.4-0.5 did better on both sequences: docs/vision.md).
struct ColorHistogramConfig {
  bool enabled = true;
  int bins = 32;                // per channel: bins^3 joint BGR bins (a grey frame is converted to BGR first), [2, 64]
  double merge_factor = 0.4;    // alpha, weight of the histogram score, [0, 1]; 0: the histogram has no effect
  double learning_rate = 0.04;  // histogram interpolation factor, (0, 1]

  void validate(std::string_view prefix = "color_histogram") const;
};

// A rescue for the scale filter when the target changes its shape (a deforming bag): DSST searches a
// few percent around the last scale and follows a slow change of size, but not a target whose
// appearance, not only its size, changes. The colour model gives an independent size: the box,
// centred on the estimate, whose mean foreground likelihood most exceeds that of the ring around
// it (over factors step^k, |k| <= search_steps). When the median of the last `frames` such factors
// is beyond exp(+-min_log_ratio) (the colour says the target is about twice or half the box), the
// scale moves `pull` of the way there in log, and the history starts again. Needs the colour
// histogram and the scale filter. Off by default; on in bacf_config() (measured with it:
// docs/vision.md).
struct ColorScaleConfig {
  bool enabled = false;
  int search_steps = 25;        // [1, 100]
  double step = 1.03;           // (1, 1.5]: 25 steps reach 0.48x and 2.09x
  int frames = 8;               // [1, 100], the median's window
  double min_log_ratio = 0.65;  // (0, search_steps x log(step)]: a factor of 1.92
  double pull = 0.2;            // (0, 1]

  void validate(std::string_view prefix = "color_scale") const;
};

// The background-aware filter's ADMM (Kiani Galoogahi et al., ICCV 2017, sec. 3). The penalty mu
// is given per window cell (the solver multiplies it by the window's cell count, the scale of the
// unnormalised DFT's energies), so it does not depend on the window's size. The paper's values
// except `penalty` (paper 1: on the development sequences' perturbed runs Crossing 0.64 against
// 0.70, Bag about the same; docs/vision.md) and `iterations` (paper 2).
struct BackgroundAwareConfig {
  double lambda = 0.01;          // ridge on the filter, (0, 1e3]
  double penalty = 0.1;          // mu of the first iteration, (0, 1e3]
  double penalty_growth = 10.0;  // beta: mu is multiplied by it after each iteration, [1, 100]
  double max_penalty = 1e4;      // mu's bound, [penalty, 1e8]
  int iterations = 3;            // ADMM iterations per learning step, [1, 20]

  void validate(std::string_view prefix = "background_aware") const;
};

// The correlation filter that gives the translation.
enum class TranslationFilter {
  kernelized,        // Henriques et al.: Gaussian-kernel ridge regression over the whole window (KCF)
  background_aware,  // Kiani Galoogahi et al.: linear, support = the target's box, learnt against
                     // the window's background (BACF)
};

struct KcfConfig {  // defaults are the paper's HOG settings (TPAMI 2015, Table 1 / sec. 6)
  int cell_size_px = 4;              // fHOG cell side, in template pixels, [1, 16]
  double padding = 1.5;              // the window is (1 + padding) x the target, [0, 5]
  // Template: a window larger than this (sqrt of its area, frame px) is shrunk to it, then cut
  // into cells. Bounds the cost per frame for a large target. [32, 512]
  double template_size_px = 128.0;
  // A window smaller than this is enlarged to it; between the two bounds it is kept at its own
  // resolution (a small target costs less). fHOG needs cells over the target: a target of 8x25 px
  // (Crossing at half resolution) covers 2x6 cells at its own resolution. [16, template_size_px]
  double min_template_size_px = 64.0;
  double kernel_sigma = 0.5;         // Gaussian kernel bandwidth (eq. 31), (0, 10]
  double lambda = 1e-4;              // ridge regularisation (eq. 17), (0, 1]
  double interp_factor = 0.02;       // linear interpolation of model and coefficients, (0, 1]
  double output_sigma_factor = 0.1;  // label std = factor * sqrt(target area) / cell, (0, 1]
  // Constant-velocity prediction: the window of a new frame is centred at the last position plus
  // motion_prediction x the velocity (frame px per frame, each frame's displacement averaged with
  // rate velocity_rate), so that a moving target lies near the window's middle: neither the cosine
  // window nor a static background that has not moved pulls the peak back towards the last
  // position. 0: off (KCF); bacf_config() 1.
  double motion_prediction = 0.0;  // [0, 1]
  double velocity_rate = 0.1;      // (0, 1]
  // Three CIE Lab channels (cell means) beside the 31 fHOG ones; false: fHOG of grey only.
  bool use_color = true;
  TranslationFilter filter = TranslationFilter::kernelized;
  BackgroundAwareConfig background_aware{};  // used with filter = background_aware
  ScaleFilterConfig scale{};
  RotationFilterConfig rotation{};
  ColorHistogramConfig color_histogram{};
  ColorScaleConfig color_scale{};  // used with color_histogram and scale enabled

  void validate(std::string_view prefix = "kcf") const;
};

// Our KCF with the background-aware translation filter: the same features, scale filter and colour
// model, the colour score merged with merge_factor 0.2 (the linear filter's response is on another
// scale than the Gaussian kernel's; docs/vision.md), the colour scale rescue on, scale samples of
// 0.16 x the target's area within [512, 3072] px and motion prediction. The tracker "bacf", DAT's
// default.
KcfConfig bacf_config();

// name() is "kcf" with the kernelized filter, "bacf" with the background-aware one.
std::unique_ptr<Tracker> make_kcf_tracker(const KcfConfig& config = {});

}  // namespace superion::vision
