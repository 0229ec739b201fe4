// The background-aware correlation filter inside our KCF (engine/vision/src/background_aware_filter.h):
// it fits its labels, its support is the target's box, it finds a shifted sample, and a static
// background does not hold its response at zero shift; and the "bacf" tracker follows a target
// over a static textured background.
#include "background_aware_filter.h"

#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <vector>

#include "superion/vision/correlation.h"
#include "superion/vision/track_metrics.h"
#include "superion/vision/tracker_factory.h"
#include "synthetic_scene.h"

namespace superion::vision {
namespace {

using testing::random_planes;

// out(p + d) = in(p), cyclically.
cv::Mat shifted(const cv::Mat& in, cv::Point d) {
  cv::Mat out(in.size(), in.type());
  for (int y = 0; y < in.rows; ++y) {
    for (int x = 0; x < in.cols; ++x) {
      out.at<float>((y + d.y + in.rows) % in.rows, (x + d.x + in.cols) % in.cols) = in.at<float>(y, x);
    }
  }
  return out;
}

cv::Point peak_shift(const cv::Mat& response) {  // (c, r) as a shift in (-n/2, n/2]
  cv::Point at;
  cv::minMaxLoc(response, nullptr, nullptr, nullptr, &at);
  return {at.x > response.cols / 2 ? at.x - response.cols : at.x, at.y > response.rows / 2 ? at.y - response.rows : at.y};
}

detail::BackgroundAwareFilter learnt(const std::vector<cv::Mat>& planes, const cv::Rect& support, int iterations,
                                     double penalty_growth = BackgroundAwareConfig{}.penalty_growth) {
  BackgroundAwareConfig config;
  config.iterations = iterations;
  config.penalty_growth = penalty_growth;
  detail::BackgroundAwareFilter filter(config);
  filter.init(gaussian_labels(planes[0].size(), 1.5), support);
  std::vector<cv::Mat> spectra;
  detail::BackgroundAwareFilter::transform(planes, cv::Mat::ones(planes[0].size(), CV_32F), spectra);
  filter.learn(spectra, 1.0);
  return filter;
}

cv::Mat response_to(const detail::BackgroundAwareFilter& filter, const std::vector<cv::Mat>& planes) {
  std::vector<cv::Mat> spectra;
  detail::BackgroundAwareFilter::transform(planes, cv::Mat::ones(planes[0].size(), CV_32F), spectra);
  return filter.response(spectra);
}

TEST(BackgroundAwareFilter, WithTheWholeWindowAsSupportItFitsItsLabels) {
  // Support = the window: no constraint, so ADMM at a constant penalty converges to the ridge
  // solution, which with 5 channels per frequency and lambda = 0.01 reproduces the labels on the
  // training sample. (With the penalty growing, as in tracking, the first iterations' shrinkage
  // stays: the default 3 iterations fit to 17 %.)
  const cv::Size size{24, 20};
  const std::vector<cv::Mat> planes = random_planes(size, 5, 7);
  const cv::Mat labels = gaussian_labels(size, 1.5);
  const detail::BackgroundAwareFilter filter = learnt(planes, {{}, size}, 20, 1.0);
  const cv::Mat r = response_to(filter, planes);
  EXPECT_LT(cv::norm(r - labels) / cv::norm(labels), 0.02);
  EXPECT_EQ(peak_shift(r), cv::Point(0, 0));
}

TEST(BackgroundAwareFilter, TheFilterLiesInItsSupport) {
  const cv::Size size{24, 20};
  const cv::Rect support{8, 6, 8, 8};
  const std::vector<cv::Mat> planes = random_planes(size, 5, 11);
  auto outside_share = [&](int iterations) {  // the filter's energy outside the support / all of it
    double inside = 0.0, all = 0.0;
    for (const cv::Mat& g : learnt(planes, support, iterations).spatial_filter()) {
      inside += cv::norm(g(support), cv::NORM_L2SQR);
      all += cv::norm(g, cv::NORM_L2SQR);
    }
    return (all - inside) / all;
  };
  // One iteration is the unconstrained ridge step: most of its energy is outside (the support is
  // 13 % of the window). With the penalty grown over the iterations, g converges to h.
  EXPECT_GT(outside_share(1), 0.5);
  EXPECT_LT(outside_share(6), 1e-3);
}

TEST(BackgroundAwareFilter, FindsACyclicallyShiftedSample) {
  const cv::Size size{24, 20};
  const std::vector<cv::Mat> planes = random_planes(size, 5, 13);
  const detail::BackgroundAwareFilter filter = learnt(planes, {8, 6, 8, 8}, 3);
  EXPECT_EQ(peak_shift(response_to(filter, planes)), cv::Point(0, 0));
  std::vector<cv::Mat> moved;
  for (const cv::Mat& p : planes) moved.push_back(shifted(p, {3, -2}));
  EXPECT_EQ(peak_shift(response_to(filter, moved)), cv::Point(3, -2));
}

TEST(BackgroundAwareFilter, AStaticBackgroundDoesNotHoldTheResponseAtZeroShift) {
  // A target (the support's 10 x 10 cells) on a background 4x its area, both random; the target
  // then moves by (3, 2) cells, the background stays. The filter learnt on the whole window
  // correlates mostly background and stays at zero shift; the background-aware one follows.
  const cv::Size size{32, 32};
  const cv::Rect support{11, 11, 10, 10};
  const std::vector<cv::Mat> background = random_planes(size, 8, 17);
  const std::vector<cv::Mat> target = random_planes(support.size(), 8, 19);
  auto scene = [&](cv::Point offset) {
    std::vector<cv::Mat> planes;
    for (std::size_t c = 0; c < background.size(); ++c) {
      planes.push_back(background[c].clone());
      target[c].copyTo(planes.back()(support + offset));
    }
    return planes;
  };
  const std::vector<cv::Mat> before = scene({0, 0}), after = scene({3, 2});
  EXPECT_EQ(peak_shift(response_to(learnt(before, support, 3), after)), cv::Point(3, 2));
  EXPECT_EQ(peak_shift(response_to(learnt(before, {{}, size}, 3), after)), cv::Point(0, 0));
}

TEST(BackgroundAwareFilter, TrackerFollowsATargetOverAStaticTexturedBackground) {
  // DAT's synthetic scene: a 160 x 120 textured target moving 3.6 px a frame to the right over a
  // static textured background (our kernelized KCF ends about 30 px behind on it by frame 20:
  // docs/vision.md, Limits).
  const cv::Mat background = testing::textured_image({480, 360}, 51);
  const cv::Mat target = testing::textured_image({160, 120}, 52, 160);
  auto at = [](int k) { return cv::Point{100 + int(std::lround(3.6 * k)), 80}; };
  std::unique_ptr<Tracker> tracker = std::move(make_tracker("bacf")).value();
  ASSERT_TRUE(tracker->init(testing::paste(background, target, at(0)), {100, 80, 160, 120}).is_ok());
  for (int k = 1; k <= 20; ++k) {
    const Result<TrackerUpdate> u = tracker->update(testing::paste(background, target, at(k)));
    ASSERT_TRUE(u.is_ok() && u.value().ok) << "frame " << k;
    const cv::Rect2d truth{double(at(k).x), double(at(k).y), 160, 120};
    EXPECT_LT(center_error_px(u.value().box, truth), 6.0) << "frame " << k;
  }
}

}  // namespace
}  // namespace superion::vision
