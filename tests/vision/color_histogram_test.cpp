// Staple's colour model inside our KCF (engine/vision/src/color_histogram.h): the foreground
// likelihood, the box scores by integral image, the options, and the merged tracker.
#include "color_histogram.h"
#include "colour_search.h"

#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>

#include <cmath>
#include <string>

#include "superion/vision/kcf.h"
#include "superion/vision/track_metrics.h"
#include "superion/vision/tracker_factory.h"

namespace superion::vision {
namespace {

// A green, noisy background with a red, noisy square of `side` px at `top_left`.
cv::Mat coloured_scene(const cv::Size& size, const cv::Point& top_left, int side, std::uint64_t seed) {
  cv::RNG rng(seed);
  cv::Mat scene(size, CV_8UC3);
  for (int y = 0; y < size.height; ++y) {
    for (int x = 0; x < size.width; ++x) {
      const bool target = x >= top_left.x && x < top_left.x + side && y >= top_left.y && y < top_left.y + side;
      const int n = rng.uniform(-25, 26);
      scene.at<cv::Vec3b>(y, x) = target ? cv::Vec3b(cv::saturate_cast<uchar>(40 + n), cv::saturate_cast<uchar>(50 + n),
                                                     cv::saturate_cast<uchar>(200 + n))
                                         : cv::Vec3b(cv::saturate_cast<uchar>(60 + n), cv::saturate_cast<uchar>(160 + n),
                                                     cv::saturate_cast<uchar>(70 + n));
    }
  }
  return scene;
}

TEST(ColorHistogram, LikelihoodSeparatesAColouredPatchFromItsBackground) {
  const cv::Mat scene = coloured_scene({80, 80}, {30, 30}, 20, 7);
  detail::ColorHistogram histogram(32);
  EXPECT_TRUE(histogram.empty());
  histogram.learn(scene, {30, 30, 20, 20}, 1.0);
  ASSERT_FALSE(histogram.empty());
  // A new draw of the same scene: the colours, not the pixels, must carry over.
  cv::Mat p;
  histogram.likelihood(coloured_scene({80, 80}, {30, 30}, 20, 8), p);
  ASSERT_EQ(p.type(), CV_32F);
  ASSERT_EQ(p.size(), scene.size());
  const cv::Rect target{30, 30, 20, 20};
  const double inside = cv::mean(p(target))[0];
  cv::Mat outside_mask(p.size(), CV_8U, cv::Scalar(255));
  outside_mask(target).setTo(0);
  const double outside = cv::mean(p, outside_mask)[0];
  EXPECT_GT(inside, 0.9);
  EXPECT_LT(outside, 0.1);
  double low = 0.0, high = 0.0;
  cv::minMaxLoc(p, &low, &high);
  EXPECT_GE(low, 0.0);
  EXPECT_LE(high, 1.0);
}

TEST(ColorHistogram, LearningRateBlendsTheModels) {
  // Learnt on a red target, then once at rate 0.5 on a blue one: both colours are half foreground.
  const cv::Mat red = coloured_scene({60, 60}, {20, 20}, 20, 1);
  cv::Mat blue = red.clone();
  blue(cv::Rect{20, 20, 20, 20}).setTo(cv::Scalar(200, 40, 40));
  detail::ColorHistogram histogram(16);
  histogram.learn(red, {20, 20, 20, 20}, 1.0);
  cv::Mat p;
  histogram.likelihood(blue, p);
  EXPECT_LT(p.at<float>(30, 30), 0.01f);  // blue never seen: 0
  histogram.learn(blue, {20, 20, 20, 20}, 0.5);
  histogram.likelihood(blue, p);
  EXPECT_GT(p.at<float>(30, 30), 0.9f);  // blue now only in the foreground
  histogram.likelihood(red, p);
  EXPECT_GT(cv::mean(p(cv::Rect{24, 24, 12, 12}))[0], 0.9);  // red still foreground
}

TEST(ColorHistogram, GreyPatchesUseOneChannel) {
  cv::Mat grey(40, 40, CV_8U, cv::Scalar(30));
  grey(cv::Rect{15, 15, 10, 10}).setTo(220);
  detail::ColorHistogram histogram(32);
  histogram.learn(grey, {15, 15, 10, 10}, 1.0);
  cv::Mat p;
  histogram.likelihood(grey, p);
  EXPECT_FLOAT_EQ(p.at<float>(20, 20), 1.0f);
  EXPECT_FLOAT_EQ(p.at<float>(2, 2), 0.0f);
}

// The direct sum the integral-image scores must equal: the box of round(box) px centred at centre +
// shift * cell, the part outside the map counting 0, over the whole box's area.
double direct_box_mean(const cv::Mat& map, const cv::Point2d& centre, const cv::Size2d& box, int cell, int dx, int dy) {
  const int bw = int(std::lround(box.width)), bh = int(std::lround(box.height));
  const int x0 = int(std::lround(centre.x + dx * cell - 0.5 * (bw - 1)));
  const int y0 = int(std::lround(centre.y + dy * cell - 0.5 * (bh - 1)));
  double sum = 0.0;
  for (int y = y0; y < y0 + bh; ++y) {
    for (int x = x0; x < x0 + bw; ++x) {
      if (x >= 0 && y >= 0 && x < map.cols && y < map.rows) sum += map.at<float>(y, x);
    }
  }
  return sum / (double(bw) * bh);
}

TEST(ColorHistogram, BoxScoresEqualDirectSumsForEveryCyclicShift) {
  cv::Mat map(17, 23, CV_32F);
  cv::RNG rng(3);
  rng.fill(map, cv::RNG::UNIFORM, 0.0, 1.0);
  const cv::Size cells{6, 5};
  for (const cv::Size2d box : {cv::Size2d{4, 5}, cv::Size2d{7.4, 3.6}, cv::Size2d{30, 30}}) {
    const cv::Point2d centre{11.0, 8.0};
    cv::Mat integral;
    cv::integral(map, integral, CV_64F);
    const cv::Mat scores = detail::box_mean_scores(integral, centre, box, 3, cells);
    ASSERT_EQ(scores.size(), cells);
    for (int r = 0; r < cells.height; ++r) {
      for (int c = 0; c < cells.width; ++c) {
        const int dx = c > cells.width / 2 ? c - cells.width : c;  // the response's cyclic layout
        const int dy = r > cells.height / 2 ? r - cells.height : r;
        EXPECT_NEAR(scores.at<float>(r, c), direct_box_mean(map, centre, box, 3, dx, dy), 1e-5)
            << "box " << box << " shift " << dx << "," << dy;
      }
    }
  }
}

std::string message(const KcfConfig& config) {
  try {
    config.validate();
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return {};
}

TEST(ColorHistogram, OptionsAreValidatedByName) {
  EXPECT_EQ(message(KcfConfig{}), "");
  KcfConfig c;
  c.color_histogram.bins = 1;
  EXPECT_NE(message(c).find("kcf.color_histogram.bins"), std::string::npos) << message(c);
  c = {};
  c.color_histogram.bins = 65;
  EXPECT_NE(message(c).find("kcf.color_histogram.bins"), std::string::npos) << message(c);
  c = {};
  c.color_histogram.merge_factor = 1.5;
  EXPECT_NE(message(c).find("kcf.color_histogram.merge_factor"), std::string::npos) << message(c);
  c = {};
  c.color_histogram.merge_factor = std::nan("");
  EXPECT_NE(message(c).find("kcf.color_histogram.merge_factor"), std::string::npos) << message(c);
  c = {};
  c.color_histogram.learning_rate = 0.0;
  EXPECT_NE(message(c).find("kcf.color_histogram.learning_rate"), std::string::npos) << message(c);
  TrackerOptions o;
  o.kcf.color_histogram.learning_rate = 2.0;
  try {
    o.validate();
    ADD_FAILURE() << "accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("trackers.kcf.color_histogram.learning_rate"), std::string::npos) << e.what();
  }
  c = {};
  c.color_scale.min_log_ratio = 1.0;  // beyond the search: 25 x log(1.03) = 0.74
  EXPECT_NE(message(c).find("kcf.color_scale.min_log_ratio"), std::string::npos) << message(c);
  c = {};
  c.color_scale.frames = 0;
  EXPECT_NE(message(c).find("kcf.color_scale.frames"), std::string::npos) << message(c);
  c = {};
  c.color_scale.pull = std::nan("");
  EXPECT_NE(message(c).find("kcf.color_scale.pull"), std::string::npos) << message(c);
  KcfConfig bad;
  bad.color_histogram.bins = 0;
  EXPECT_THROW(make_kcf_tracker(bad), std::invalid_argument);
}

// The histogram's scores are aligned with the correlation response: with the colour model alone
// (merge_factor 1) the tracker follows a red square over a green background, whose noise the
// correlation filter could not tell from the square's.
TEST(ColorHistogram, ColourAloneFollowsAMovingColouredSquare) {
  KcfConfig config;
  config.color_histogram.merge_factor = 1.0;
  config.scale.enabled = false;
  std::unique_ptr<Tracker> kcf = make_kcf_tracker(config);
  const auto at = [](int k) { return cv::Point{40 + 3 * k, 50 + 2 * k}; };
  ASSERT_TRUE(kcf->init(coloured_scene({240, 200}, at(0), 30, 100), cv::Rect2d{cv::Point2d(at(0)), cv::Size2d{30, 30}})
                  .is_ok());
  double worst = 1.0;
  for (int k = 1; k <= 20; ++k) {
    const Result<TrackerUpdate> u = kcf->update(coloured_scene({240, 200}, at(k), 30, std::uint64_t(100 + k)));
    ASSERT_TRUE(u.is_ok()) << u.error();
    EXPECT_TRUE(u.value().ok);
    worst = std::min(worst, iou(u.value().box, cv::Rect2d{cv::Point2d(at(k)), cv::Size2d{30, 30}}));
  }
  EXPECT_GT(worst, 0.75);
}

// The colour scale rescue's search: the box whose mean most exceeds its ring's is the square's.
TEST(ColorHistogram, BestBoxFactorFindsTheSizeOfABrightSquare) {
  cv::Mat map(128, 128, CV_32F, cv::Scalar(0.1));
  map(cv::Rect{49, 49, 30, 30}).setTo(0.9);  // 30 px, centred at 63.5 (pixel-centre coordinates)
  const cv::Point2d centre{63.5, 63.5};
  cv::Mat integral;
  cv::integral(map, integral, CV_64F);
  for (const double side : {60.0, 20.0, 30.0}) {
    const double factor = detail::best_box_factor(integral, centre, {side, side}, 25, 1.03);
    EXPECT_NEAR(factor * side, 30.0, 1.5) << side;
  }
  const cv::Mat flat(128, 128, CV_32F, cv::Scalar(0.5));
  cv::integral(flat, integral, CV_64F);
  EXPECT_EQ(detail::best_box_factor(integral, centre, {40, 40}, 25, 1.03), 1.0);
}

// A red target on a green background that suddenly takes under half its size, with a new texture
// (a deforming bag): the scale filter, which matches appearance, stays near the old size; the
// colour scale rescue brings the box down to the target.
TEST(ColorHistogram, TheColourScaleRescueFollowsATargetThatChangesShape) {
  const cv::Mat before = coloured_scene({260, 220}, {106, 86}, 48, 300);  // centred at (129.5, 109.5)
  const cv::Mat after = coloured_scene({260, 220}, {120, 100}, 20, 300);  // the same background
  const cv::Rect2d target{120, 100, 20, 20};
  double side[2] = {0.0, 0.0}, overlap[2] = {0.0, 0.0};
  for (const bool rescue : {true, false}) {
    KcfConfig config = bacf_config();
    config.color_scale.enabled = rescue;
    std::unique_ptr<Tracker> tracker = make_kcf_tracker(config);
    ASSERT_TRUE(tracker->init(before, cv::Rect2d{106, 86, 48, 48}).is_ok());
    cv::Rect2d box;
    for (int k = 1; k <= 40; ++k) {
      const Result<TrackerUpdate> u = tracker->update(k < 5 ? before : after);
      ASSERT_TRUE(u.is_ok()) << u.error();
      box = u.value().box;
    }
    side[rescue ? 0 : 1] = std::sqrt(box.area());
    overlap[rescue ? 0 : 1] = iou(box, target);
  }
  // Measured: 40.7 px (IoU 0.24) with the rescue, 48.1 px (0.17) without. The rescue stops once the
  // colour's size is within exp(min_log_ratio) = 1.9x of the box: it undoes a gross error only.
  // Between its pulls the scale filter, whose model still holds the old view, creeps back up by
  // fractions of a step (refine_peak); with DSST's whole steps it stays put and the box ends at
  // 35.1 px (IoU 0.33).
  EXPECT_LT(side[0], 42.0);
  EXPECT_GT(side[1], 46.0);
  EXPECT_GT(overlap[0], overlap[1] + 0.05);
}

// merge_factor 0 computes the histogram but leaves the correlation filter's result unchanged.
// DAT's colour search (colour_search.h): learnt from the red square against the whole green
// frame, it finds the square anywhere in another frame, within the coarse scale's step, at a
// contrast close to the ROI's; a frame without the square gives a low contrast; and a
// box larger than the frame, or an unlearnt search, finds nothing.
TEST(ColourSearch, FindsTheTargetAnywhereByItsColours) {
  detail::ColourSearch search;
  EXPECT_TRUE(search.empty());
  EXPECT_FALSE(search.find(coloured_scene({320, 240}, {40, 30}, 48, 1), {48, 48}).has_value());
  ASSERT_TRUE(search.learn(coloured_scene({320, 240}, {40, 30}, 48, 1), {40, 30, 48, 48}));
  EXPECT_GT(search.reference_contrast(), 0.6);
  const std::optional<detail::ColourSearch::Candidate> found = search.find(coloured_scene({320, 240}, {230, 160}, 48, 2), {48, 48});
  ASSERT_TRUE(found.has_value());
  EXPECT_GT(iou(found->box, {230, 160, 48, 48}), 0.7);
  EXPECT_NEAR(found->box.width, 48.0, 1e-9);
  EXPECT_GT(found->contrast, 0.8 * search.reference_contrast());
  // No square: nothing with the target's colours.
  cv::Mat green = coloured_scene({320, 240}, {0, 0}, 0, 3);
  const std::optional<detail::ColourSearch::Candidate> none = search.find(green, {48, 48});
  ASSERT_TRUE(none.has_value());
  EXPECT_LT(none->contrast, 0.2 * search.reference_contrast());
  EXPECT_FALSE(search.find(green, {400, 48}).has_value());  // wider than the frame
  // An ROI of the whole frame leaves no background to learn.
  detail::ColourSearch whole;
  EXPECT_FALSE(whole.learn(green, {0, 0, 320, 240}));
  EXPECT_TRUE(whole.empty());
}

// Every frame format DAT accepts is searched as 8-bit BGR (16-bit, 4 channels, grey); a frame of
// another kind gives nothing, and nothing throws.
TEST(ColourSearch, TakesEveryAcceptedFrameFormatAndRefusesOthers) {
  const cv::Mat scene = coloured_scene({320, 240}, {40, 30}, 48, 1), moved = coloured_scene({320, 240}, {200, 120}, 48, 2);
  detail::ColourSearch search;
  cv::Mat deep, bgra;
  scene.convertTo(deep, CV_16UC3, 257.0);
  ASSERT_TRUE(search.learn(deep, {40, 30, 48, 48}));
  cv::cvtColor(moved, bgra, cv::COLOR_BGR2BGRA);
  const std::optional<detail::ColourSearch::Candidate> found = search.find(bgra, {48, 48});
  ASSERT_TRUE(found.has_value());
  EXPECT_GT(iou(found->box, {200, 120, 48, 48}), 0.7);
  cv::Mat grey;
  cv::cvtColor(moved, grey, cv::COLOR_BGR2GRAY);
  EXPECT_TRUE(search.find(grey, {48, 48}).has_value());
  const cv::Mat two_channels(240, 320, CV_8UC2, cv::Scalar(10, 20));
  EXPECT_FALSE(search.find(two_channels, {48, 48}).has_value());
  detail::ColourSearch other;
  EXPECT_FALSE(other.learn(two_channels, {40, 30, 48, 48}));
  EXPECT_FALSE(search.find(scene, {0, 48}).has_value());  // no size
}

TEST(ColorHistogram, ZeroMergeFactorIsThePlainFilter) {
  KcfConfig with;
  with.color_histogram.merge_factor = 0.0;
  KcfConfig without;
  without.color_histogram.enabled = false;
  std::unique_ptr<Tracker> a = make_kcf_tracker(with);
  std::unique_ptr<Tracker> b = make_kcf_tracker(without);
  const auto at = [](int k) { return cv::Point{40 + 3 * k, 50 + 2 * k}; };
  const cv::Rect2d box{cv::Point2d(at(0)), cv::Size2d{30, 30}};
  ASSERT_TRUE(a->init(coloured_scene({240, 200}, at(0), 30, 5), box).is_ok());
  ASSERT_TRUE(b->init(coloured_scene({240, 200}, at(0), 30, 5), box).is_ok());
  for (int k = 1; k <= 5; ++k) {
    const cv::Mat frame = coloured_scene({240, 200}, at(k), 30, std::uint64_t(5 + k));
    const Result<TrackerUpdate> ua = a->update(frame);
    const Result<TrackerUpdate> ub = b->update(frame);
    ASSERT_TRUE(ua.is_ok() && ub.is_ok());
    EXPECT_DOUBLE_EQ(ua.value().box.x, ub.value().box.x);
    EXPECT_DOUBLE_EQ(ua.value().box.y, ub.value().box.y);
    EXPECT_DOUBLE_EQ(ua.value().box.width, ub.value().box.width);
    EXPECT_FLOAT_EQ(ua.value().psr, ub.value().psr);
  }
}

}  // namespace
}  // namespace superion::vision
