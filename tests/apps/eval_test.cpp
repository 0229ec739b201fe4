// superion-eval's tracking evaluation: the JSON reader, the OTB robustness protocols and degraded
// copies, the success plot, and `track` / `plot-success` end to end on a small generated OTB-style
// sequence (a textured patch moving over a textured background, one frame without ground truth).
// The real-data test runs on ../shared/data/vision/otb_crossing and skips when it is absent.
#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <sys/wait.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <utility>

#include "data_dir.h"
#include "json_value.h"
#include "success_plot.h"
#include "track_protocols.h"

namespace superion::eval {
namespace {

namespace fs = std::filesystem;

// ---- JSON reader --------------------------------------------------------------------------------

TEST(EvalJson, ReadsTheEvaluatorsShapes) {
  const Result<json::Value> v = json::parse(
      R"( {"sequence": "a \"b\"\\c\u00e9", "frames": 120, "auc": 0.7317, "neg": -1.5e-3, "ok": true, "no": false,
           "none": null, "curve": [1.0, 0.5, 0], "runs": [{"tracker": "dat"}, {}], "empty": []} )");
  ASSERT_TRUE(v.is_ok()) << v.error();
  const json::Value& o = v.value();
  ASSERT_TRUE(o.is_object());
  EXPECT_EQ(o.find("sequence")->as_string(), "a \"b\"\\c\xc3\xa9");
  EXPECT_DOUBLE_EQ(o.find("frames")->as_number(), 120.0);
  EXPECT_DOUBLE_EQ(o.find("auc")->as_number(), 0.7317);
  EXPECT_DOUBLE_EQ(o.find("neg")->as_number(), -1.5e-3);
  EXPECT_TRUE(o.find("ok")->as_bool());
  EXPECT_FALSE(o.find("no")->as_bool());
  EXPECT_TRUE(o.find("none")->is_null());
  ASSERT_EQ(o.find("curve")->items().size(), 3u);
  EXPECT_DOUBLE_EQ(o.find("curve")->items()[1].as_number(), 0.5);
  EXPECT_EQ(o.find("runs")->items()[0].find("tracker")->as_string(), "dat");
  EXPECT_TRUE(o.find("runs")->items()[1].is_object());
  EXPECT_TRUE(o.find("empty")->items().empty());
  EXPECT_EQ(o.find("absent"), nullptr);
  EXPECT_EQ(o.find("frames")->find("x"), nullptr);  // not an object
}

TEST(EvalJson, MalformedTextIsAnErrorNamingTheLine) {
  for (const char* bad : {"", "{", "{\"a\": }", "{\"a\" 1}", "[1, 2", "[1 2]", "{\"a\": 1,}", "tru", "01", "1.",
                          "\"unterminated", "{\"a\": 1} trailing", "{a: 1}", "\"bad \\q escape\"", "-"}) {
    const Result<json::Value> v = json::parse(bad);
    EXPECT_FALSE(v.is_ok()) << "accepted: " << bad;
  }
  const Result<json::Value> v = json::parse("{\n  \"a\": [1,\n  2,, 3]\n}");
  ASSERT_FALSE(v.is_ok());
  EXPECT_NE(v.error().find("line 3"), std::string::npos) << v.error();
  std::string deep(200, '[');
  EXPECT_FALSE(json::parse(deep + std::string(200, ']')).is_ok());  // nesting is bounded
}

// ---- protocols and degraded copies --------------------------------------------------------------

TEST(EvalProtocols, TreStartsAtTenPercentStepsAndSkipsFramesWithoutTruth) {
  Truth truth(120, cv::Rect2d{10, 10, 20, 20});
  std::vector<std::size_t> starts = tre_start_frames(truth, 0, 120);
  EXPECT_EQ(starts, (std::vector<std::size_t>{0, 12, 24, 36, 48, 60, 72, 84}));
  truth[12] = std::nullopt;
  truth[13] = std::nullopt;
  truth[0] = std::nullopt;  // the plain run starts at the first frame with a box: 1
  starts = tre_start_frames(truth, 1, 119);
  ASSERT_EQ(starts.size(), 8u);
  EXPECT_EQ(starts[0], 1u);
  EXPECT_EQ(starts[1], 14u);  // 1 + 11 = 12 has no box, nor 13
  for (std::size_t s : starts) EXPECT_TRUE(truth[s].has_value());
  // Too short for distinct starts: fewer runs, never duplicates.
  EXPECT_EQ(tre_start_frames(Truth(3, cv::Rect2d{0, 0, 5, 5}), 0, 3), (std::vector<std::size_t>{0, 1, 2}));
}

TEST(EvalProtocols, SreHasEightRunsShiftedAndScaledAboutTheCentre) {
  const std::vector<SrePerturbation> runs = sre_perturbations();
  ASSERT_EQ(runs.size(), 8u);
  const cv::Rect2d box{100, 50, 40, 20};
  for (const SrePerturbation& p : runs) {
    EXPECT_DOUBLE_EQ(std::abs(p.dx), 0.1);
    EXPECT_DOUBLE_EQ(std::abs(p.dy), 0.1);
    EXPECT_TRUE(p.scale == 0.9 || p.scale == 1.1);
    const cv::Rect2d b = perturb(box, p);
    EXPECT_NEAR(b.x + b.width / 2, 120.0 + 40 * p.dx, 1e-9);
    EXPECT_NEAR(b.y + b.height / 2, 60.0 + 20 * p.dy, 1e-9);
    EXPECT_NEAR(b.width, 40 * p.scale, 1e-9);
    EXPECT_NEAR(b.height, 20 * p.scale, 1e-9);
  }
  for (std::size_t i = 0; i < runs.size(); ++i) {
    for (std::size_t j = 0; j < i; ++j) {
      EXPECT_FALSE(runs[i].dx == runs[j].dx && runs[i].dy == runs[j].dy && runs[i].scale == runs[j].scale);
    }
  }
}

TEST(EvalDegrade, HalfAndDoubleResolutionKeepTheGroundTruthOnTheTarget) {
  cv::Mat frame(75, 101, CV_8UC3, cv::Scalar::all(0));  // odd sizes on purpose
  const cv::Rect2d target{20, 10, 40, 30};
  frame(cv::Rect(target)).setTo(cv::Scalar::all(255));
  for (const auto& [kind, size] : {std::pair{"half", cv::Size{50, 37}}, std::pair{"double", cv::Size{202, 150}}}) {
    const Result<Degradation> d = Degradation::parse(kind);
    ASSERT_TRUE(d.is_ok());
    const cv::Mat resized = d.value().apply(frame, 0);
    EXPECT_EQ(resized.size(), d.value().size(frame.size())) << kind;
    EXPECT_EQ(resized.size(), size) << kind;
    const std::optional<cv::Rect2d> box = d.value().box(target, frame.size());
    ASSERT_TRUE(box.has_value());
    cv::Mat grey, mask;
    cv::cvtColor(resized, grey, cv::COLOR_BGR2GRAY);
    cv::threshold(grey, mask, 127, 255, cv::THRESH_BINARY);
    const cv::Rect bright = cv::boundingRect(mask);
    EXPECT_NEAR(bright.x, box->x, 1.0) << kind;
    EXPECT_NEAR(bright.y, box->y, 1.0) << kind;
    EXPECT_NEAR(bright.width, box->width, 1.0) << kind;
    EXPECT_NEAR(bright.height, box->height, 1.0) << kind;
    EXPECT_FALSE(d.value().box(std::nullopt, frame.size()).has_value()) << kind;  // absent stays absent
  }
  EXPECT_EQ(*Degradation::parse("double").value().box(target, frame.size()), (cv::Rect2d{40, 20, 80, 60}));
  // Doubled, then halved: the original size and box.
  const Degradation there_and_back = Degradation::parse("double,half").value();
  EXPECT_EQ(there_and_back.apply(frame, 0).size(), frame.size());
  EXPECT_EQ(*there_and_back.box(target, frame.size()), target);
  // Twice halved: a quarter.
  const Result<Degradation> quarter = Degradation::parse("half,noise,half");
  ASSERT_TRUE(quarter.is_ok());
  EXPECT_EQ(quarter.value().apply(frame, 3).size(), quarter.value().size(frame.size()));
  EXPECT_NEAR(quarter.value().box(target, frame.size())->width, 10.0, 0.5);
}

TEST(EvalDegrade, EveryKindKeepsTheFrameUsableAndTheTruthUnchanged) {
  cv::Mat frame(60, 80, CV_8UC3);
  cv::randu(frame, 60, 200);
  const cv::Rect2d target{5, 6, 30, 20};
  for (const std::string& kind : degrade_names()) {
    Result<Degradation> d = Degradation::parse(kind);
    ASSERT_TRUE(d.is_ok()) << kind;
    // Fitted to a sequence (EvalDegrade.EdgeCuts..., ZoomEnlarges..., RotateTurns..., SpinTurns...,
    // RollTurns...).
    if (kind == "edge" || kind == "zoom" || kind == "rotate" || kind == "spin" || kind == "roll") continue;
    EXPECT_EQ(d.value().spec(), kind);
    const cv::Mat out = d.value().apply(frame, 7, target, 20);  // a run's 21st frame: an occluded one
    EXPECT_EQ(out.type(), frame.type()) << kind;
    if (reorders_frames(kind)) {  // the order changes (EvalDegrade.ReverseAndFast...), not the pixels
      EXPECT_EQ(cv::norm(out, frame, cv::NORM_INF), 0.0) << kind;
      EXPECT_EQ(*d.value().box(target, frame.size()), target) << kind;
      continue;
    }
    EXPECT_EQ(d.value().order(5), (std::vector<std::size_t>{0, 1, 2, 3, 4})) << kind;
    if (kind == "half" || kind == "double") continue;  // EvalDegrade.HalfAndDoubleResolution...
    EXPECT_EQ(out.size(), frame.size()) << kind;
    EXPECT_EQ(*d.value().box(target, frame.size()), target) << kind;
    EXPECT_GT(cv::norm(out, frame, cv::NORM_L1), 0.0) << kind;
  }
  const Result<Degradation> dark = Degradation::parse("dark");
  EXPECT_NEAR(cv::mean(dark.value().apply(frame, 0))[0], cv::mean(frame)[0] / 2, 1.0);
  const cv::Mat gray = Degradation::parse("gray").value().apply(frame, 0);
  std::vector<cv::Mat> channels;
  cv::split(gray, channels);
  EXPECT_EQ(cv::norm(channels[0], channels[1], cv::NORM_INF) + cv::norm(channels[0], channels[2], cv::NORM_INF), 0.0);
  const Result<Degradation> noise = Degradation::parse("noise");
  const cv::Mat a = noise.value().apply(frame, 4), b = noise.value().apply(frame, 4), c = noise.value().apply(frame, 5);
  EXPECT_EQ(cv::norm(a, b, cv::NORM_L1), 0.0);  // the same frame gets the same noise in every run
  EXPECT_GT(cv::norm(a, c, cv::NORM_L1), 0.0);
  cv::Mat diff;
  cv::absdiff(a, frame, diff);
  const double rms = std::sqrt(cv::mean(diff.mul(diff))[0]);
  EXPECT_NEAR(rms, 10.0, 1.5);  // sigma 10 (nothing saturates: frame values 60..200)
  EXPECT_FALSE(Degradation::parse("fog").is_ok());
  EXPECT_NE(Degradation::parse("noise,fog").error().find("known: noise"), std::string::npos);
  EXPECT_TRUE(Degradation::parse("").value().empty());
}

TEST(EvalDegrade, OccludeCoversTheGrownTruthBoxOnEightFramesOfEveryFortyOfARun) {
  cv::Mat frame(90, 120, CV_8UC3);
  cv::randu(frame, 0, 255);
  const cv::Rect2d target{40, 30, 20, 10};
  const cv::Rect grown{38, 29, 24, 12};  // 20 % larger, same centre
  const Degradation occlude = Degradation::parse("occlude").value();
  cv::Mat outside = cv::Mat::ones(frame.size(), CV_8UC1);
  outside(grown).setTo(0);
  for (const std::size_t index : {std::size_t(0), std::size_t(19), std::size_t(28), std::size_t(39), std::size_t(59)}) {
    EXPECT_EQ(cv::norm(occlude.apply(frame, 1000 + index, target, index), frame, cv::NORM_INF), 0.0) << index;
  }
  // Counted from the run's start, not the sequence's: a run started at frame 20 sees its target.
  EXPECT_EQ(cv::norm(occlude.apply(frame, 20, target, 0), frame, cv::NORM_INF), 0.0);
  const cv::Mat first = occlude.apply(frame, 3, target, 20);
  for (const std::size_t index : {std::size_t(20), std::size_t(27), std::size_t(60), std::size_t(67)}) {
    const cv::Mat out = occlude.apply(frame, 1000 + index, target, index);
    EXPECT_EQ(cv::norm(out, frame, cv::NORM_INF, outside), 0.0) << index;  // nothing else touched
    EXPECT_EQ(cv::norm(out(grown), first(grown), cv::NORM_INF), 0.0) << index;  // the same occluder
    // The occluder is grey, of mid levels, and hides the target entirely.
    std::vector<cv::Mat> channels;
    cv::split(out(grown), channels);
    EXPECT_EQ(cv::norm(channels[0], channels[2], cv::NORM_INF), 0.0);
    double lo = 0, hi = 0;
    cv::minMaxLoc(channels[1], &lo, &hi);
    EXPECT_GE(lo, 60.0);
    EXPECT_LE(hi, 160.0);
    EXPECT_GT(cv::norm(out(grown), frame(grown), cv::NORM_L1), 0.0);
  }
  EXPECT_EQ(cv::norm(occlude.apply(frame, 20, std::nullopt, 20), frame, cv::NORM_INF), 0.0);  // no box: nothing
  // After "half" the occluder covers the halved box, before it the box it becomes: either way the
  // target of the half-size frame is hidden.
  const Degradation half = Degradation::parse("half").value();
  const cv::Rect half_box{20, 15, 10, 5};
  for (const char* chain : {"half,occlude", "occlude,half"}) {
    const cv::Mat out = Degradation::parse(chain).value().apply(frame, 21, target, 21);
    const cv::Mat plain = half.apply(frame, 21);
    ASSERT_EQ(out.size(), plain.size()) << chain;
    EXPECT_GT(cv::norm(out(half_box), plain(half_box), cv::NORM_L1), 100.0 * 3 * 0.5) << chain;
    EXPECT_EQ(cv::norm(out(cv::Rect(0, 0, 15, 45)), plain(cv::Rect(0, 0, 15, 45)), cv::NORM_INF), 0.0) << chain;
  }
}

TEST(EvalDegrade, EdgeCutsTheViewWhereTheTargetTravels) {
  const cv::Size size{200, 100};
  cv::Mat frame(size, CV_8UC3);
  cv::randu(frame, 0, 255);
  // The target starts at x 120 (centre 130) and travels left to centre 40, a little up and down:
  // the left side is cut through that furthest centre.
  Truth truth = {cv::Rect2d{120, 40, 20, 20}, std::nullopt, cv::Rect2d{70, 35, 20, 20}, cv::Rect2d{30, 45, 20, 20},
                 cv::Rect2d{100, 40, 20, 20}};
  Degradation edge = Degradation::parse("edge").value();
  EXPECT_THROW((void)edge.size(size), std::logic_error);  // not fitted: no silent full frame
  ASSERT_TRUE(edge.fit(truth, size).is_ok());
  EXPECT_EQ(edge.size(size), (cv::Size{160, 100}));
  const cv::Mat out = edge.apply(frame, 3);
  ASSERT_EQ(out.size(), edge.size(size));
  EXPECT_EQ(cv::norm(out, frame(cv::Rect(40, 0, 160, 100)), cv::NORM_INF), 0.0);
  // The truth shifted into the window and cut to it: the furthest box is half out of view.
  EXPECT_EQ(*edge.box(truth[0], size), (cv::Rect2d{80, 40, 20, 20}));
  EXPECT_EQ(*edge.box(truth[3], size), (cv::Rect2d{0, 45, 10, 20}));
  EXPECT_FALSE(edge.box(cv::Rect2d{0, 40, 20, 20}, size).has_value());  // wholly out of view: absent
  // Downwards furthest, from a start near the top; with "half" first, in the halved coordinates.
  const Truth falling = {cv::Rect2d{10, 10, 20, 20}, cv::Rect2d{12, 70, 20, 20}};
  ASSERT_TRUE(edge.fit(falling, size).is_ok());
  EXPECT_EQ(edge.size(size), (cv::Size{200, 80}));
  Degradation half_edge = Degradation::parse("half,edge").value();
  ASSERT_TRUE(half_edge.fit(falling, size).is_ok());
  EXPECT_EQ(half_edge.size(size), (cv::Size{100, 40}));
  EXPECT_EQ(half_edge.apply(frame, 0).size(), (cv::Size{100, 40}));
  // Played backwards the start is the last box, which travels up: the top is cut, through the
  // furthest centre (y 20).
  ASSERT_TRUE(edge.fit(Truth{falling[1], falling[0]}, size).is_ok());
  EXPECT_EQ(edge.size(size), (cv::Size{200, 80}));
  EXPECT_EQ(*edge.box(falling[1], size), (cv::Rect2d{12, 50, 20, 20}));
  EXPECT_EQ(*edge.box(falling[0], size), (cv::Rect2d{10, 0, 20, 10}));
  // A target that hardly travels: the cut would go through the start box, so it runs along it.
  const Truth still = {cv::Rect2d{100, 40, 20, 20}, cv::Rect2d{95, 40, 20, 20}};
  ASSERT_TRUE(edge.fit(still, size).is_ok());
  EXPECT_EQ(*edge.box(still[0], size), (cv::Rect2d{0, 40, 20, 20}));
  EXPECT_EQ(*edge.box(still[1], size), (cv::Rect2d{0, 40, 15, 20}));
  EXPECT_FALSE(edge.fit(Truth{std::nullopt}, size).is_ok());
  // Chains without "edge" need no fit, and fitting them changes nothing.
  Degradation noise = Degradation::parse("noise").value();
  EXPECT_TRUE(noise.fit(Truth{std::nullopt}, size).is_ok());
  EXPECT_EQ(noise.size(size), size);
}

// The bounding box of a BGR frame's bright pixels (above mid-grey).
cv::Rect bright_box(const cv::Mat& bgr) {
  cv::Mat grey, mask;
  cv::cvtColor(bgr, grey, cv::COLOR_BGR2GRAY);
  cv::threshold(grey, mask, 127, 255, cv::THRESH_BINARY);
  return cv::boundingRect(mask);
}

// The pixels follow the truth: a bright square at `box` of a black frame lands, in the copy's
// played frame `index`, where box() says (`expected`), and the first frame is left as it is.
void expect_pixels_follow_the_truth(const Degradation& d, const cv::Size& size, const cv::Rect2d& box, std::size_t index,
                                    const cv::Rect2d& expected) {
  cv::Mat frame(size, CV_8UC3, cv::Scalar::all(0));
  frame(cv::Rect(box)).setTo(cv::Scalar::all(255));
  EXPECT_EQ(cv::norm(d.apply(frame, 0), frame, cv::NORM_INF), 0.0);
  const cv::Mat out = d.apply(frame, index);
  ASSERT_EQ(out.size(), size);
  const cv::Rect bright = bright_box(out);
  EXPECT_NEAR(bright.x, expected.x, 1.0);
  EXPECT_NEAR(bright.y, expected.y, 1.0);
  EXPECT_NEAR(bright.width, expected.width, 1.5);
  EXPECT_NEAR(bright.height, expected.height, 1.5);
}

TEST(EvalDegrade, ZoomEnlargesTheTargetSteadilyAndKeepsItInView) {
  const cv::Size size{200, 100};
  // Centres from x 60 to 140 (middle 100), y 50: the zoom is about (100, 50).
  Truth truth;
  for (int k = 0; k < 11; ++k) truth.push_back(cv::Rect2d{50.0 + 8 * k, 40, 20, 20});
  truth[5] = std::nullopt;
  Degradation zoom = Degradation::parse("zoom").value();
  EXPECT_THROW((void)zoom.box(truth[0], size, 0), std::logic_error);
  ASSERT_TRUE(zoom.fit(truth, size).is_ok());
  EXPECT_EQ(zoom.size(size), size);
  // The first frame is the frame itself; the last is zoomed by 1 / s_end, with every box in view.
  EXPECT_EQ(*zoom.box(truth[0], size, 0), *truth[0]);
  const cv::Rect2d last = *zoom.box(truth[10], size, 10);
  const double gain = last.width / 20.0;
  EXPECT_GT(gain, 1.2);
  EXPECT_LE(gain, 2.0 + 1e-9);
  EXPECT_NEAR(last.height, 20.0 * gain, 1e-9);
  double previous = 20.0;
  for (std::size_t k = 0; k < truth.size(); ++k) {
    if (!truth[k]) continue;
    const cv::Rect2d b = *zoom.box(truth[k], size, k);
    EXPECT_GE(b.width, previous - 1e-9) << k;  // steadily larger
    previous = b.width;
    EXPECT_GE(b.x, -1e-6) << k;
    EXPECT_LE(b.x + b.width, 200.0 + 1e-6) << k;
  }
  // At the strongest zoom the last box touches the view's edge: a stronger one would lose it.
  EXPECT_NEAR(last.x + last.width, 200.0, 0.02 * 200.0 / 0.5);
  expect_pixels_follow_the_truth(zoom, size, *truth[10], 10, last);
  // A target that crosses the whole frame leaves no room to zoom: s_end = 1, the frames unchanged.
  const Truth across = {cv::Rect2d{0, 40, 20, 20}, cv::Rect2d{180, 40, 20, 20}};
  ASSERT_TRUE(zoom.fit(across, size).is_ok());
  EXPECT_EQ(*zoom.box(across[1], size, 1), *across[1]);
  EXPECT_FALSE(zoom.fit(Truth{std::nullopt}, size).is_ok());
}

TEST(EvalDegrade, RotateTurnsTheViewSteadilyAndMarksTheTurnedTargetsBoundingBox) {
  const cv::Size size{200, 200};
  // Centres from x 70 to 130 (middle 100), y 100: the turn is about the frame's middle.
  Truth truth;
  for (int k = 0; k < 11; ++k) truth.push_back(cv::Rect2d{60.0 + 6 * k, 90, 20, 20});
  Degradation rotate = Degradation::parse("rotate").value();
  EXPECT_THROW((void)rotate.box(truth[0], size, 0), std::logic_error);
  ASSERT_TRUE(rotate.fit(truth, size).is_ok());
  EXPECT_EQ(rotate.size(size), size);
  // The first frame is the frame itself; every box stays in view and ends turned by 90 degrees
  // about (99.5, 99.5) (pixel centres): the last box, centred at (130, 100), goes to (100, 130).
  EXPECT_EQ(*rotate.box(truth[0], size, 0), *truth[0]);
  const cv::Rect2d last = *rotate.box(truth[10], size, 10);
  EXPECT_NEAR(last.x + 0.5 * last.width, 100.0, 1e-6);
  EXPECT_NEAR(last.y + 0.5 * last.height, 130.0, 1e-6);
  EXPECT_NEAR(last.width, 20.0, 1e-6);  // a square turned by 90 degrees
  // Half way, 45 degrees: the square's bounding box is sqrt(2) times its side.
  const cv::Rect2d middle = *rotate.box(truth[5], size, 5);
  EXPECT_NEAR(middle.width, 20.0 * std::sqrt(2.0), 1e-6);
  expect_pixels_follow_the_truth(rotate, size, *truth[10], 10, last);
  // Clockwise on screen: the part of the frame right of the middle goes below it.
  cv::Mat marked(size, CV_8UC3, cv::Scalar::all(0));
  marked(cv::Rect(170, 95, 10, 10)).setTo(cv::Scalar::all(255));
  const cv::Rect turned = bright_box(rotate.apply(marked, 10));
  EXPECT_NEAR(turned.x + 0.5 * turned.width, 100.0, 1.5);
  EXPECT_NEAR(turned.y + 0.5 * turned.height, 175.0, 1.5);
  // A target that would leave the view turned by 90 degrees gets a smaller turn.
  const Truth wide = {cv::Rect2d{0, 90, 20, 20}, cv::Rect2d{180, 90, 20, 20}};
  const cv::Size flat{200, 120};
  ASSERT_TRUE(rotate.fit(wide, flat).is_ok());
  const cv::Rect2d end = *rotate.box(wide[1], flat, 1);
  EXPECT_GE(end.y + 0.5 * end.height, 0.0);
  EXPECT_LE(end.y + 0.5 * end.height, 120.0);
  EXPECT_GT(end.y + 0.5 * end.height, 100.0 + 1.0);  // turned a little, clockwise: the right end goes down
  EXPECT_FALSE(rotate.fit(Truth{std::nullopt}, size).is_ok());
}

TEST(EvalDegrade, SpinTurnsTheTargetAFullTurnWhereItIs) {
  const cv::Size size{200, 200};
  // A 40 x 10 target moving right; frame 4 has no box (the target absent).
  Truth truth;
  for (int k = 0; k < 9; ++k) truth.push_back(cv::Rect2d{40.0 + 10 * k, 95, 40, 10});
  truth[4] = std::nullopt;
  Degradation spin = Degradation::parse("spin").value();
  EXPECT_THROW((void)spin.box(truth[0], size, 0), std::logic_error);
  ASSERT_TRUE(spin.fit(truth, size).is_ok());
  EXPECT_EQ(spin.size(size), size);
  EXPECT_EQ(*spin.box(truth[0], size, 0), *truth[0]);
  // Played frame k of 9 is turned by 45 k degrees about its own box's centre: the box stays
  // centred where it was, and its bounding box is that of the turned 40 x 10 box.
  for (std::size_t k : {1u, 2u, 6u, 8u}) {
    SCOPED_TRACE(k);
    const cv::Rect2d b = *spin.box(truth[k], size, k);
    EXPECT_NEAR(b.x + 0.5 * b.width, truth[k]->x + 20.0, 1e-6);
    EXPECT_NEAR(b.y + 0.5 * b.height, 100.0, 1e-6);
    const double a = CV_PI / 4.0 * double(k);
    EXPECT_NEAR(b.width, 40.0 * std::abs(std::cos(a)) + 10.0 * std::abs(std::sin(a)), 1e-6);
    EXPECT_NEAR(b.height, 40.0 * std::abs(std::sin(a)) + 10.0 * std::abs(std::cos(a)), 1e-6);
  }
  // A full turn at the last frame: the box as it was.
  const cv::Rect2d last = *spin.box(truth[8], size, 8);
  EXPECT_NEAR(last.width, 40.0, 1e-6);
  EXPECT_NEAR(last.height, 10.0, 1e-6);
  expect_pixels_follow_the_truth(spin, size, *truth[2], 2, *spin.box(truth[2], size, 2));  // upright at 90 degrees
  // The frame without a box turns about the last centre seen (frame 3's): a bright mark there
  // stays there.
  cv::Mat marked(size, CV_8UC3, cv::Scalar::all(0));
  marked(cv::Rect(87, 97, 6, 6)).setTo(cv::Scalar::all(255));  // frame 3's centre, (90, 100)
  const cv::Rect kept = bright_box(spin.apply(marked, 4));
  EXPECT_NEAR(kept.x + 0.5 * kept.width, 90.0, 1.0);
  EXPECT_NEAR(kept.y + 0.5 * kept.height, 100.0, 1.0);
  EXPECT_FALSE(spin.fit(Truth{std::nullopt}, size).is_ok());
}

TEST(EvalDegrade, RollTurnsTheTargetAFullTurnWithinTheMiddleThird) {
  const cv::Size size{200, 200};
  // A still 40 x 10 target over 12 played frames: upright on frames 0-4, turning by 90 degrees a
  // frame over frames 4-8 (n / 3 = 4 to 2 n / 3 = 8), upright again from frame 8 on.
  const Truth truth(12, cv::Rect2d{80, 95, 40, 10});
  Degradation roll = Degradation::parse("roll").value();
  ASSERT_TRUE(roll.fit(truth, size).is_ok());
  EXPECT_EQ(roll.spec(), "roll");
  for (std::size_t k = 0; k < truth.size(); ++k) {
    SCOPED_TRACE(k);
    const cv::Rect2d b = *roll.box(truth[k], size, k);
    EXPECT_NEAR(b.x + 0.5 * b.width, 100.0, 1e-6);
    EXPECT_NEAR(b.y + 0.5 * b.height, 100.0, 1e-6);
    const bool across = k == 5 || k == 7;  // 90 and 270 degrees
    EXPECT_NEAR(b.width, across ? 10.0 : 40.0, 1e-6);
    EXPECT_NEAR(b.height, across ? 40.0 : 10.0, 1e-6);
  }
  // Before the roll the frame is as it was; half-way (frame 6, 180 degrees) it is turned over
  // about the target: a mark left of the target's centre shows right of it.
  cv::Mat marked(size, CV_8UC3, cv::Scalar::all(0));
  marked(cv::Rect(67, 97, 6, 6)).setTo(cv::Scalar::all(255));  // centred at (70, 100)
  EXPECT_EQ(cv::norm(roll.apply(marked, 3), marked, cv::NORM_INF), 0.0);
  const cv::Rect over = bright_box(roll.apply(marked, 6));
  EXPECT_NEAR(over.x + 0.5 * over.width, 130.0, 1.0);
  EXPECT_NEAR(over.y + 0.5 * over.height, 100.0, 1.0);
  EXPECT_EQ(cv::norm(roll.apply(marked, 10), marked, cv::NORM_INF), 0.0);
}

TEST(EvalDegrade, ReverseAndFastReorderTheFramesInTheOrderOfTheChain) {
  using Order = std::vector<std::size_t>;
  EXPECT_EQ(Degradation::parse("reverse").value().order(5), (Order{4, 3, 2, 1, 0}));
  EXPECT_EQ(Degradation::parse("fast").value().order(5), (Order{0, 2, 4}));
  EXPECT_EQ(Degradation::parse("fast").value().order(6), (Order{0, 2, 4}));
  // Left to right: every second frame of the reversed sequence starts at its last frame; the
  // reversed fast copy ends at its first.
  EXPECT_EQ(Degradation::parse("reverse,fast").value().order(6), (Order{5, 3, 1}));
  EXPECT_EQ(Degradation::parse("fast,reverse").value().order(6), (Order{4, 2, 0}));
  EXPECT_EQ(Degradation::parse("fast,fast").value().order(9), (Order{0, 4, 8}));
  EXPECT_EQ(Degradation::parse("noise,reverse").value().spec(), "noise,reverse");
  EXPECT_TRUE(Degradation::parse("reverse").value().order(0).empty());
  EXPECT_EQ(Degradation::parse("fast").value().order(1), (Order{0}));
  EXPECT_FALSE(reorders_frames("half"));
}

// ---- success plot -------------------------------------------------------------------------------

TEST(EvalPlot, ReadsOneRunOrARunsObjectAndMergesBySequence) {
  const Result<json::Value> one = json::parse(
      R"({"sequence": "s1", "tracker": "a", "success_auc": 0.5, "success_curve": [1, 0.5, 0],
          "tre": {"mean_auc": 0.4, "success_curve": [1, 0.2, 0]}})");
  const Result<json::Value> many = json::parse(
      R"({"sequence": "s1", "runs": [{"sequence": "s1", "tracker": "b", "success_auc": 0.25, "success_curve": [0.5, 0.25, 0]},
          {"sequence": "s2", "tracker": "b", "degrade": "noise", "success_auc": 0.25, "success_curve": [0.5, 0.25, 0]}]})");
  ASSERT_TRUE(one.is_ok() && many.is_ok());
  std::vector<PlotPanel> panels;
  ASSERT_TRUE(add_plot_runs(one.value(), "ope", panels).is_ok());
  ASSERT_TRUE(add_plot_runs(many.value(), "ope", panels).is_ok());
  ASSERT_EQ(panels.size(), 2u);
  EXPECT_EQ(panels[0].sequence, "s1");
  EXPECT_EQ(panels[0].curves.size(), 2u);
  EXPECT_EQ(panels[1].sequence, "s2 (noise)");
  std::vector<PlotPanel> tre;
  ASSERT_TRUE(add_plot_runs(one.value(), "tre", tre).is_ok());
  EXPECT_DOUBLE_EQ(tre[0].curves[0].auc, 0.4);
  const Status no_sre = add_plot_runs(one.value(), "sre", tre);
  ASSERT_FALSE(no_sre.is_ok());
  EXPECT_NE(no_sre.message().find("--sre"), std::string::npos) << no_sre.message();

  for (const char* bad : {R"({"sequence": "s", "tracker": "a", "success_auc": 0.5})",
                          R"({"sequence": "s", "tracker": "a", "success_auc": 0.5, "success_curve": [1, "x"]})",
                          R"({"sequence": "s", "tracker": "a", "success_auc": 0.5, "success_curve": [1, 1.5]})",
                          R"({"tracker": "a", "success_auc": 0.5, "success_curve": [1, 0]})",
                          R"({"runs": 3})", R"({"runs": []})", R"(42)"}) {
    std::vector<PlotPanel> p;
    const Result<json::Value> doc = json::parse(bad);
    ASSERT_TRUE(doc.is_ok()) << bad;
    EXPECT_FALSE(add_plot_runs(doc.value(), "ope", p).is_ok()) << bad;
  }
}

TEST(EvalPlot, ImageSizeFollowsTheLayoutAndCurvesAreDrawn) {
  PlotLayout layout;
  EXPECT_EQ(plot_size(1, layout), (cv::Size{760, 480}));
  EXPECT_EQ(plot_size(2, layout), (cv::Size{1520, 480}));
  EXPECT_EQ(plot_size(3, layout), (cv::Size{1520, 960}));
  layout.columns = 3;
  layout.panel_width = 500;
  layout.panel_height = 300;
  EXPECT_EQ(plot_size(3, layout), (cv::Size{1500, 300}));
  const PlotPanel panel{"seq", {{"a", {1.0, 0.9, 0.5, 0.1, 0.0}, 0.5}, {"b", {1.0, 0.9, 0.5, 0.1, 0.0}, 0.5}}};
  const cv::Mat image = draw_success_plot({panel}, PlotLayout{});
  ASSERT_EQ(image.size(), (cv::Size{760, 480}));
  ASSERT_EQ(image.type(), CV_8UC3);
  // Coloured (non-grey) pixels: the curves and the legend samples.
  int coloured = 0;
  for (int y = 0; y < image.rows; ++y) {
    for (int x = 0; x < image.cols; ++x) {
      const cv::Vec3b p = image.at<cv::Vec3b>(y, x);
      coloured += (std::abs(p[0] - p[1]) > 40 || std::abs(p[1] - p[2]) > 40) ? 1 : 0;
    }
  }
  EXPECT_GT(coloured, 500);
}

// ---- superion-eval end to end ------------------------------------------------------------------

struct Output {
  int exit_code = -1;
  std::string out;  // stdout
  std::string err;  // stderr
};

std::string read_text(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

Output run_eval(const std::string& args, const fs::path& work) {
  const fs::path err = work / "stderr.txt";
  const std::string command = std::string(SUPERION_EVAL) + " " + args + " 2>" + err.string();
  Output o;
  FILE* pipe = popen(command.c_str(), "r");
  if (pipe == nullptr) return o;
  char buffer[4096];
  std::size_t n = 0;
  while ((n = fread(buffer, 1, sizeof buffer, pipe)) > 0) o.out.append(buffer, n);
  const int status = pclose(pipe);
  o.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  o.err = read_text(err);
  return o;
}

// A textured 28x22 patch moving right and down over a fixed textured background, 40 frames of
// 160x120; OTB ground truth (1-based), frame 25 without a box (NaN row).
fs::path make_sequence(const fs::path& dir, const std::string& name) {
  const fs::path seq = dir / name;
  fs::create_directories(seq / "img");
  cv::RNG rng(17);
  cv::Mat background(120, 160, CV_8UC3), patch(22, 28, CV_8UC3);
  rng.fill(background, cv::RNG::UNIFORM, 40, 120);
  cv::GaussianBlur(background, background, {7, 7}, 0);
  rng.fill(patch, cv::RNG::UNIFORM, 0, 255);
  cv::GaussianBlur(patch, patch, {3, 3}, 0);
  patch(cv::Rect(4, 4, 20, 14)) += cv::Scalar(60, 90, 120);
  std::ofstream gt(seq / "groundtruth_rect.txt");
  for (int i = 0; i < 40; ++i) {
    const int x = 30 + int(std::lround(1.5 * i)), y = 40 + i / 2;
    cv::Mat frame = background.clone();
    patch.copyTo(frame(cv::Rect(x, y, patch.cols, patch.rows)));
    char file[32];
    std::snprintf(file, sizeof file, "%04d.png", i + 1);
    cv::imwrite((seq / "img" / file).string(), frame);
    if (i == 25) {
      gt << "NaN,NaN,NaN,NaN\n";
    } else {
      gt << x + 1 << "," << y + 1 << "," << patch.cols << "," << patch.rows << "\n";
    }
  }
  return seq;
}

class EvalTrack : public ::testing::Test {
 protected:
  void SetUp() override {
    work_ = fs::temp_directory_path() / ("superion_eval_test_" + std::to_string(::getpid()) + "_" +
                                         ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(work_);
    fs::create_directories(work_);
  }
  void TearDown() override { fs::remove_all(work_); }

  json::Value parse_output(const Output& o) {
    EXPECT_EQ(o.exit_code, 0) << o.err;
    Result<json::Value> v = json::parse(o.out);
    EXPECT_TRUE(v.is_ok()) << (v.is_ok() ? "" : v.error()) << "\n" << o.out;
    return v.is_ok() ? std::move(v).value() : json::Value{};
  }

  fs::path work_;
};

double mean_of(const json::Value& curve) {
  double sum = 0.0;
  for (const json::Value& v : curve.items()) sum += v.as_number();
  return sum / double(curve.items().size());
}

void expect_curves_consistent(const json::Value& run) {
  const json::Value* success = run.find("success_curve");
  const json::Value* precision = run.find("precision_curve");
  ASSERT_NE(success, nullptr);
  ASSERT_NE(precision, nullptr);
  ASSERT_EQ(success->items().size(), 21u);
  ASSERT_EQ(precision->items().size(), 51u);
  EXPECT_NEAR(mean_of(*success), run.find("success_auc")->as_number(), 2e-4);  // 4 decimals each
  EXPECT_NEAR(precision->items()[20].as_number(), run.find("precision_20px")->as_number(), 1e-9);
  for (std::size_t t = 1; t < success->items().size(); ++t) {
    EXPECT_LE(success->items()[t].as_number(), success->items()[t - 1].as_number());
  }
  for (std::size_t d = 1; d < precision->items().size(); ++d) {
    EXPECT_GE(precision->items()[d].as_number(), precision->items()[d - 1].as_number());
  }
}

TEST_F(EvalTrack, JsonHasCurvesConsistentWithTheScoresAndKeepsItsShape) {
  const fs::path seq = make_sequence(work_, "synthetic");
  // One tracker: one run object (the existing keys unchanged).
  const json::Value one = parse_output(run_eval("track --sequence " + seq.string() + " --tracker kcf --json", work_));
  ASSERT_TRUE(one.is_object());
  EXPECT_EQ(one.find("runs"), nullptr);
  for (const char* key : {"sequence", "tracker", "frames", "scored_frames", "success_auc", "precision_20px", "fps",
                          "cpu_fps", "detections", "lost_frames", "held_frames"}) {
    EXPECT_NE(one.find(key), nullptr) << key;
  }
  EXPECT_EQ(one.find("sequence")->as_string(), "synthetic");
  EXPECT_DOUBLE_EQ(one.find("frames")->as_number(), 40.0);
  EXPECT_DOUBLE_EQ(one.find("scored_frames")->as_number(), 39.0);  // the NaN row is not scored
  EXPECT_EQ(one.find("tre"), nullptr);
  EXPECT_EQ(one.find("degrade"), nullptr);
  expect_curves_consistent(one);
  EXPECT_GT(one.find("success_auc")->as_number(), 0.5);  // the generated patch is easy to track

  // Several: {sequence, frames, runs: [...], baseline, versus_baseline}.
  const json::Value many = parse_output(
      run_eval("track --sequence " + seq.string() + " --tracker kcf,struck,dat --baseline struck --json", work_));
  ASSERT_NE(many.find("runs"), nullptr);
  ASSERT_EQ(many.find("runs")->items().size(), 3u);
  EXPECT_EQ(many.find("baseline")->as_string(), "struck");
  EXPECT_EQ(many.find("versus_baseline")->items().size(), 2u);
  for (const json::Value& run : many.find("runs")->items()) expect_curves_consistent(run);
  EXPECT_DOUBLE_EQ(many.find("runs")->items()[0].find("success_auc")->as_number(), one.find("success_auc")->as_number());
}

TEST_F(EvalTrack, BoxesAreWrittenInOtbLayoutOnePerFrame) {
  const fs::path seq = make_sequence(work_, "synthetic");
  const fs::path boxes = work_ / "boxes";
  const Output o = run_eval("track --sequence " + seq.string() + " --tracker kcf,struck --boxes " + boxes.string(), work_);
  ASSERT_EQ(o.exit_code, 0) << o.err;
  for (const char* tracker : {"kcf", "struck"}) {
    std::ifstream in(boxes / (std::string(tracker) + ".txt"));
    ASSERT_TRUE(in) << tracker;
    std::vector<std::array<double, 4>> rows;
    std::string line;
    while (std::getline(in, line)) {
      std::array<double, 4> r{};
      ASSERT_EQ(std::sscanf(line.c_str(), "%lf,%lf,%lf,%lf", &r[0], &r[1], &r[2], &r[3]), 4) << line;
      rows.push_back(r);
    }
    ASSERT_EQ(rows.size(), 40u) << tracker;
    // The first is the initial box as the ground truth gives it (1-based); the patch moves right.
    EXPECT_NEAR(rows[0][0], 31.0, 1e-6);
    EXPECT_NEAR(rows[0][1], 41.0, 1e-6);
    EXPECT_NEAR(rows[0][2], 28.0, 1e-6);
    EXPECT_NEAR(rows[0][3], 22.0, 1e-6);
    EXPECT_GT(rows[39][0], rows[0][0] + 30.0) << tracker;
  }
  // Beside them, the truth they were scored against, in the same layout; NaN where it has none.
  std::ifstream truth(boxes / "groundtruth_rect.txt");
  std::vector<std::string> rows;
  for (std::string line; std::getline(truth, line);) rows.push_back(line);
  ASSERT_EQ(rows.size(), 40u);
  EXPECT_EQ(rows[0], "31.00,41.00,28.00,22.00");
  EXPECT_EQ(rows[25], "NaN,NaN,NaN,NaN");
  // A folder that cannot be made is an error with a message, not a silent skip.
  std::ofstream(work_ / "file") << "x";
  const Output bad = run_eval("track --sequence " + seq.string() + " --tracker kcf --boxes " + (work_ / "file" / "sub").string(), work_);
  EXPECT_NE(bad.exit_code, 0);
  EXPECT_FALSE(bad.err.empty());
}

TEST_F(EvalTrack, TreAndSreRunCountsAndTreFirstRunIsThePlainRun) {
  const fs::path seq = make_sequence(work_, "synthetic");
  const json::Value v =
      parse_output(run_eval("track --sequence " + seq.string() + " --tracker kcf,struck --tre --sre --json", work_));
  ASSERT_EQ(v.find("runs")->items().size(), 2u);
  for (const json::Value& run : v.find("runs")->items()) {
    const json::Value* tre = run.find("tre");
    const json::Value* sre = run.find("sre");
    ASSERT_NE(tre, nullptr);
    ASSERT_NE(sre, nullptr);
    const std::vector<json::Value>& tre_runs = tre->find("runs")->items();
    const std::vector<json::Value>& sre_runs = sre->find("runs")->items();
    ASSERT_EQ(tre_runs.size(), 8u);
    ASSERT_EQ(sre_runs.size(), 8u);
    EXPECT_DOUBLE_EQ(tre->find("run_count")->as_number(), 8.0);
    EXPECT_DOUBLE_EQ(sre->find("run_count")->as_number(), 8.0);
    // TRE starts: 0, 4, ..., 28 of 40 frames; each run to the end.
    for (std::size_t k = 0; k < tre_runs.size(); ++k) {
      EXPECT_DOUBLE_EQ(tre_runs[k].find("start_frame")->as_number(), double(4 * k));
      EXPECT_DOUBLE_EQ(tre_runs[k].find("frames")->as_number(), double(40 - 4 * k));
    }
    // The first TRE run is the plain run.
    EXPECT_DOUBLE_EQ(tre_runs[0].find("success_auc")->as_number(), run.find("success_auc")->as_number());
    EXPECT_DOUBLE_EQ(tre_runs[0].find("precision_20px")->as_number(), run.find("precision_20px")->as_number());
    EXPECT_DOUBLE_EQ(tre_runs[0].find("scored_frames")->as_number(), run.find("scored_frames")->as_number());
    // Means, and the mean curves' means.
    for (const json::Value* r : {tre, sre}) {
      double mean = 0.0;
      for (const json::Value& x : r->find("runs")->items()) mean += x.find("success_auc")->as_number() / 8.0;
      EXPECT_NEAR(r->find("mean_auc")->as_number(), mean, 2e-4);
      ASSERT_EQ(r->find("success_curve")->items().size(), 21u);
      EXPECT_NEAR(mean_of(*r->find("success_curve")), r->find("mean_auc")->as_number(), 3e-4);
    }
    for (const json::Value& s : sre_runs) {
      EXPECT_DOUBLE_EQ(std::abs(s.find("dx")->as_number()), 0.1);
      EXPECT_DOUBLE_EQ(s.find("frames")->as_number(), 40.0);
      EXPECT_LT(s.find("success_auc")->as_number(), run.find("success_auc")->as_number() + 0.2);
    }
  }
  // The text output has both tables.
  const Output text = run_eval("track --sequence " + seq.string() + " --tracker kcf --tre --sre", work_);
  EXPECT_EQ(text.exit_code, 0) << text.err;
  EXPECT_NE(text.out.find("TRE (8 runs from frames 0, 4, 8"), std::string::npos) << text.out;
  EXPECT_NE(text.out.find("SRE (8 runs"), std::string::npos) << text.out;
}

TEST_F(EvalTrack, DegradedCopiesAreTrackedAndReported) {
  const fs::path seq = make_sequence(work_, "synthetic");
  for (const std::string kind : {"noise", "blur", "dark", "jpeg", "half", "occlude", "zoom"}) {
    const json::Value v =
        parse_output(run_eval("track --sequence " + seq.string() + " --tracker kcf --json --degrade " + kind, work_));
    ASSERT_NE(v.find("degrade"), nullptr) << kind;
    EXPECT_EQ(v.find("degrade")->as_string(), kind);
    EXPECT_DOUBLE_EQ(v.find("scored_frames")->as_number(), 39.0) << kind;
    expect_curves_consistent(v);
    // Mild degradations of an easy sequence: still tracked (the truth was scaled with "half").
    EXPECT_GT(v.find("success_auc")->as_number(), 0.4) << kind;
  }
  // Reordered copies: reverse plays all 40 frames from the last (39 with a box, frame 25 has none),
  // fast every second one (frames 0, 2, ..., 38: 20, all with a box). The tracker starts on the
  // copy's first frame with the truth's box there, and it still follows the patch.
  for (const auto& [kind, frames, scored] : {std::tuple{"reverse", 40.0, 39.0}, std::tuple{"fast", 20.0, 20.0}}) {
    const fs::path boxes = work_ / kind;
    const json::Value v = parse_output(run_eval("track --sequence " + seq.string() + " --tracker kcf --json --boxes " +
                                                    boxes.string() + " --degrade " + kind,
                                                work_));
    EXPECT_EQ(v.find("degrade")->as_string(), kind);
    EXPECT_DOUBLE_EQ(v.find("frames")->as_number(), frames) << kind;
    EXPECT_DOUBLE_EQ(v.find("scored_frames")->as_number(), scored) << kind;
    expect_curves_consistent(v);
    EXPECT_GT(v.find("success_auc")->as_number(), 0.4) << kind;
    std::ifstream in(boxes / "kcf.txt");
    std::string first_row;
    std::getline(in, first_row);
    // The first box is the start: the last frame's truth (x 30 + 1.5 * 39 rounded, y 40 + 19,
    // 1-based) for reverse, the first frame's for fast.
    const std::string first_xy = first_row.substr(0, first_row.find(',', first_row.find(',') + 1));
    EXPECT_EQ(first_xy, std::string(kind) == "reverse" ? "90.00,60.00" : "31.00,41.00") << kind << ": " << first_row;
  }
  // The view cut on the right, where the patch travels, through its last centre (x 89 + 14): the
  // patch reaches the edge and half of it leaves the view; the truth is the part in view. DAT keeps
  // the box its tracker vouches for at the border.
  {
    const fs::path boxes = work_ / "edge";
    const json::Value v = parse_output(run_eval("track --sequence " + seq.string() + " --tracker kcf,dat --json --boxes " +
                                                    boxes.string() + " --degrade edge",
                                                work_));
    EXPECT_EQ(v.find("degrade")->as_string(), "edge");
    for (const json::Value& run : v.find("runs")->items()) {
      const std::string tracker = run.find("tracker")->as_string();
      EXPECT_DOUBLE_EQ(run.find("scored_frames")->as_number(), 39.0) << tracker;
      EXPECT_DOUBLE_EQ(run.find("lost_frames")->as_number(), 0.0) << tracker;
      EXPECT_GT(run.find("success_auc")->as_number(), 0.4) << tracker;
      expect_curves_consistent(run);
      std::ifstream in(boxes / (tracker + ".txt"));
      std::string row, last;
      while (std::getline(in, row)) last = row;
      double x = 0, y = 0, w = 0, h = 0;
      ASSERT_EQ(std::sscanf(last.c_str(), "%lf,%lf,%lf,%lf", &x, &y, &w, &h), 4) << last;
      EXPECT_LE(x - 1 + w, 103.0 + 1e-6) << tracker << ": " << last;  // inside the 103 px wide view
      EXPECT_GT(x - 1 + w, 100.0) << tracker << ": " << last;         // and at its edge
    }
    // The truth written beside the boxes is the copy's: the last box cut to its part in view.
    std::ifstream in(boxes / "groundtruth_rect.txt");
    std::string row, last;
    while (std::getline(in, row)) last = row;
    EXPECT_EQ(last, "90.00,60.00,14.00,22.00");
  }
  const Output text = run_eval("track --sequence " + seq.string() + " --tracker kcf --degrade half,noise", work_);
  EXPECT_EQ(text.exit_code, 0) << text.err;
  EXPECT_NE(text.out.find("degraded: half,noise"), std::string::npos) << text.out;
  const Output bad = run_eval("track --sequence " + seq.string() + " --tracker kcf --degrade fog", work_);
  EXPECT_NE(bad.exit_code, 0);
  EXPECT_NE(bad.err.find("unknown degradation 'fog'"), std::string::npos) << bad.err;
}

TEST_F(EvalTrack, PlotSuccessWritesAPngAndFailsClearlyOnBadInput) {
  const fs::path a = make_sequence(work_, "seq_a");
  const fs::path b = make_sequence(work_, "seq_b");
  std::ofstream(work_ / "a.json") << run_eval("track --sequence " + a.string() + " --tracker kcf,struck --json --tre", work_).out;
  std::ofstream(work_ / "b.json") << run_eval("track --sequence " + b.string() + " --tracker kcf --json", work_).out;
  const fs::path png = work_ / "plot.png";
  Output o = run_eval("plot-success --input " + (work_ / "a.json").string() + " " + (work_ / "b.json").string() +
                          " --output " + png.string(),
                      work_);
  ASSERT_EQ(o.exit_code, 0) << o.err;
  EXPECT_NE(o.out.find("2 panel(s), 3 curve(s)"), std::string::npos) << o.out;
  cv::Mat image = cv::imread(png.string(), cv::IMREAD_UNCHANGED);
  ASSERT_FALSE(image.empty());
  EXPECT_EQ(image.size(), (cv::Size{1520, 480}));  // two 760x480 panels side by side
  EXPECT_EQ(image.channels(), 3);

  // TRE curves, one panel, a chosen size.
  o = run_eval("plot-success --input " + (work_ / "a.json").string() + " --protocol tre --panel-width 600 --panel-height 400 --output " +
                   png.string(),
               work_);
  ASSERT_EQ(o.exit_code, 0) << o.err;
  image = cv::imread(png.string(), cv::IMREAD_UNCHANGED);
  EXPECT_EQ(image.size(), (cv::Size{600, 400}));
  // b.json has no TRE.
  o = run_eval("plot-success --input " + (work_ / "b.json").string() + " --protocol tre --output " + png.string(), work_);
  EXPECT_NE(o.exit_code, 0);
  EXPECT_NE(o.err.find("b.json"), std::string::npos) << o.err;
  EXPECT_NE(o.err.find("--tre"), std::string::npos) << o.err;

  // Malformed, missing, and not the evaluator's JSON: a message naming the file, non-zero exit.
  std::ofstream(work_ / "bad.json") << "{\"sequence\": \"x\", \"runs\": [";
  fs::remove(png);
  o = run_eval("plot-success --input " + (work_ / "bad.json").string() + " --output " + png.string(), work_);
  EXPECT_NE(o.exit_code, 0);
  EXPECT_NE(o.err.find("bad.json: not valid JSON: line 1"), std::string::npos) << o.err;
  EXPECT_FALSE(fs::exists(png));
  o = run_eval("plot-success --input " + (work_ / "missing.json").string() + " --output " + png.string(), work_);
  EXPECT_NE(o.exit_code, 0);
  EXPECT_NE(o.err.find("cannot read " + (work_ / "missing.json").string()), std::string::npos) << o.err;
  std::ofstream(work_ / "other.json") << "{\"dataset\": \"graf\", \"pairs\": []}";
  o = run_eval("plot-success --input " + (work_ / "other.json").string() + " --output " + png.string(), work_);
  EXPECT_NE(o.exit_code, 0);
  EXPECT_NE(o.err.find("not superion-eval track --json output"), std::string::npos) << o.err;
  o = run_eval("plot-success --input " + (work_ / "a.json").string() + " --output " + (work_ / "no_such_dir" / "p.png").string(),
               work_);
  EXPECT_NE(o.exit_code, 0);
  EXPECT_NE(o.err.find("cannot write"), std::string::npos) << o.err;
}

TEST(EvalRealData, CrossingTreFirstRunIsThePlainRun) {
  SUPERION_REQUIRE_DATA(crossing, "vision/otb_crossing");
  const fs::path work = fs::temp_directory_path() / ("superion_eval_real_" + std::to_string(::getpid()));
  fs::create_directories(work);
  const Output o = run_eval("track --sequence " + crossing.string() + " --tracker kcf --tre --json", work);
  fs::remove_all(work);
  ASSERT_EQ(o.exit_code, 0) << o.err;
  const Result<json::Value> v = json::parse(o.out);
  ASSERT_TRUE(v.is_ok()) << v.error();
  const json::Value* tre = v.value().find("tre");
  ASSERT_NE(tre, nullptr);
  ASSERT_EQ(tre->find("runs")->items().size(), 8u);
  EXPECT_DOUBLE_EQ(tre->find("runs")->items()[0].find("success_auc")->as_number(), v.value().find("success_auc")->as_number());
  expect_curves_consistent(v.value());
  EXPECT_GT(v.value().find("success_auc")->as_number(), 0.5);
}

}  // namespace
}  // namespace superion::eval
