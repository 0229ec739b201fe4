// Stereo: a synthetic textured pair of a fronto-parallel plane at a known depth, rendered with a
// known disparity, gives back that depth (both calibration forms: rectified P1/P2/Q and raw
// K1/D1/K2/D2/R/T); invalid disparities are NaN; bad calibrations and pairs are clear errors.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>
#include <unistd.h>

#include <cmath>
#include <fstream>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "superion/drivers/stereo.h"

namespace superion::drivers {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

constexpr int kWidth = 320, kHeight = 240;
constexpr double kFocal = 300.0, kBaseline = 0.1, kDepth = 2.0;  // disparity f b / Z = 15 px
constexpr double kCx = 160.0, kCy = 120.0;

fs::path temp_dir() {
  const fs::path p = fs::temp_directory_path() / ("superion_stereo_test_" + std::to_string(getpid()));
  fs::create_directories(p);
  return p;
}

// A random texture blurred to blobs of a few pixels: what block matching needs.
cv::Mat texture(int width, int height) {
  cv::Mat noise(height, width, CV_8UC1);
  cv::RNG rng(42);
  rng.fill(noise, cv::RNG::UNIFORM, 0, 256);
  cv::Mat t;
  cv::GaussianBlur(noise, t, {0, 0}, 1.2);
  cv::normalize(t, t, 0, 255, cv::NORM_MINMAX);
  return t;
}

// The plane's pair: in rectified stereo a point at x in the left image is at x - d in the right.
std::pair<cv::Mat, cv::Mat> plane_pair(double depth_m) {
  const int d = static_cast<int>(std::lround(kFocal * kBaseline / depth_m));
  const cv::Mat t = texture(kWidth + d, kHeight);
  cv::Mat left, right;
  cv::cvtColor(t(cv::Rect(0, 0, kWidth, kHeight)), left, cv::COLOR_GRAY2BGR);
  cv::cvtColor(t(cv::Rect(d, 0, kWidth, kHeight)), right, cv::COLOR_GRAY2BGR);
  return {left, right};
}

void write_rectified_calibration(const fs::path& file) {
  cv::FileStorage fs(file.string(), cv::FileStorage::WRITE);
  const cv::Mat P1 = (cv::Mat_<double>(3, 4) << kFocal, 0, kCx, 0, 0, kFocal, kCy, 0, 0, 0, 1, 0);
  const cv::Mat P2 = (cv::Mat_<double>(3, 4) << kFocal, 0, kCx, -kFocal * kBaseline, 0, kFocal, kCy, 0, 0, 0, 1, 0);
  // OpenCV's Q for a horizontal pair: Z = f / (d / B).
  const cv::Mat Q = (cv::Mat_<double>(4, 4) << 1, 0, 0, -kCx, 0, 1, 0, -kCy, 0, 0, 0, kFocal, 0, 0, 1.0 / kBaseline, 0);
  fs << "image_width" << kWidth << "image_height" << kHeight << "P1" << P1 << "P2" << P2 << "Q" << Q;
}

struct DepthStats {
  double median_z = NAN;
  double valid_fraction = 0;
  bool border_is_nan = false;
  double x_error_m = NAN;  // lateral coordinate of a central point vs (u - cx) Z / f
};

DepthStats depth_stats(const recognition::InputCloud& cloud) {
  DepthStats s;
  std::vector<double> z;
  for (const auto& p : cloud) {
    if (std::isfinite(p.z)) z.push_back(p.z);
  }
  s.valid_fraction = static_cast<double>(z.size()) / static_cast<double>(cloud.size());
  if (!z.empty()) {
    std::nth_element(z.begin(), z.begin() + static_cast<long>(z.size() / 2), z.end());
    s.median_z = z[z.size() / 2];
  }
  s.border_is_nan = !std::isfinite(cloud(2, kHeight / 2).z);  // left of the matching range: no disparity
  const auto& c = cloud(240, 60);
  if (std::isfinite(c.z)) s.x_error_m = std::abs(c.x - (240 - kCx) * c.z / kFocal);
  return s;
}

TEST(Stereo, RecoversTheDepthOfAFrontoParallelPlaneFromARectifiedCalibration) {
  const fs::path dir = temp_dir();
  write_rectified_calibration(dir / "rectified.yaml");
  auto calibration = load_stereo_calibration(dir / "rectified.yaml");
  ASSERT_TRUE(calibration) << calibration.error();
  EXPECT_FALSE(calibration.value().needs_rectification());
  auto maker = StereoCloudMaker::create(calibration.value());
  ASSERT_TRUE(maker) << maker.error();
  const auto [left, right] = plane_pair(kDepth);
  auto cloud = maker.value().compute(left, right);
  ASSERT_TRUE(cloud) << cloud.error();
  ASSERT_EQ(cloud.value()->width, static_cast<std::uint32_t>(kWidth));  // organised, NaN where invalid
  ASSERT_EQ(cloud.value()->height, static_cast<std::uint32_t>(kHeight));
  const DepthStats s = depth_stats(*cloud.value());
  EXPECT_NEAR(s.median_z, kDepth, 0.02 * kDepth);
  EXPECT_GT(s.valid_fraction, 0.6);
  EXPECT_TRUE(s.border_is_nan);
  EXPECT_LT(s.x_error_m, 0.01);
  fs::remove_all(dir);
}

TEST(Stereo, RectifiesARawCalibrationAndRecoversTheDepth) {
  const fs::path dir = temp_dir();
  {
    cv::FileStorage fs((dir / "raw.yaml").string(), cv::FileStorage::WRITE);
    const cv::Mat K = (cv::Mat_<double>(3, 3) << kFocal, 0, kCx, 0, kFocal, kCy, 0, 0, 1);
    fs << "image_width" << kWidth << "image_height" << kHeight << "K1" << K << "D1" << cv::Mat::zeros(1, 5, CV_64F) << "K2" << K
       << "D2" << cv::Mat::zeros(1, 5, CV_64F) << "R" << cv::Mat::eye(3, 3, CV_64F)
       << "T" << (cv::Mat_<double>(3, 1) << -kBaseline, 0, 0);  // the right camera 0.1 m to the right
  }
  auto calibration = load_stereo_calibration(dir / "raw.yaml");
  ASSERT_TRUE(calibration) << calibration.error();
  EXPECT_TRUE(calibration.value().needs_rectification());
  auto maker = StereoCloudMaker::create(calibration.value());
  ASSERT_TRUE(maker) << maker.error();
  const auto [left, right] = plane_pair(kDepth);
  auto cloud = maker.value().compute(left, right);
  ASSERT_TRUE(cloud) << cloud.error();
  const DepthStats s = depth_stats(*cloud.value());
  EXPECT_NEAR(s.median_z, kDepth, 0.03 * kDepth);
  EXPECT_GT(s.valid_fraction, 0.5);
  fs::remove_all(dir);
}

TEST(Stereo, ADifferentDepthGivesADifferentDistance) {
  const fs::path dir = temp_dir();
  write_rectified_calibration(dir / "rectified.yaml");
  auto maker = StereoCloudMaker::create(load_stereo_calibration(dir / "rectified.yaml").value());
  ASSERT_TRUE(maker);
  const auto [left, right] = plane_pair(1.0);  // 30 px
  auto cloud = maker.value().compute(left, right);
  ASSERT_TRUE(cloud) << cloud.error();
  EXPECT_NEAR(depth_stats(*cloud.value()).median_z, 1.0, 0.02);
  fs::remove_all(dir);
}

TEST(Stereo, BadPairsAndCalibrationsAreClearErrors) {
  const fs::path dir = temp_dir();
  EXPECT_THAT(load_stereo_calibration(dir / "absent.yaml").error(), HasSubstr("no such file"));
  {
    cv::FileStorage fs((dir / "short.yaml").string(), cv::FileStorage::WRITE);
    fs << "P1" << cv::Mat::eye(3, 3, CV_64F) << "P2" << cv::Mat::eye(3, 4, CV_64F) << "Q" << cv::Mat::eye(4, 4, CV_64F);
  }
  EXPECT_THAT(load_stereo_calibration(dir / "short.yaml").error(), HasSubstr("P1: 9 values, expected 3x4"));
  std::ofstream(dir / "empty.yaml") << "%YAML:1.0\nfoo: 1\n";
  EXPECT_THAT(load_stereo_calibration(dir / "empty.yaml").error(), HasSubstr("neither K1"));
  StereoMatcherConfig bad;
  bad.num_disparities = 20;
  write_rectified_calibration(dir / "rectified.yaml");
  const auto calibration = load_stereo_calibration(dir / "rectified.yaml").value();
  EXPECT_THAT(StereoCloudMaker::create(calibration, bad).error(), HasSubstr("stereo.num_disparities"));
  auto maker = StereoCloudMaker::create(calibration).value();
  const cv::Mat flat(kHeight, kWidth, CV_8UC3, cv::Scalar(90, 90, 90));
  EXPECT_THAT(maker.compute(flat, flat).error(), HasSubstr("no valid disparity"));
  EXPECT_THAT(maker.compute(cv::Mat(), flat).error(), HasSubstr("left image is empty"));
  EXPECT_THAT(maker.compute(flat, cv::Mat(100, 100, CV_8UC3)).error(), HasSubstr("right image is 100x100"));
  fs::remove_all(dir);
}

TEST(StereoFolder, PlaysPairsAndReportsACorruptImageByName) {
  const fs::path dir = temp_dir() / "pairs";
  fs::create_directories(dir / "left");
  fs::create_directories(dir / "right");
  const auto [left, right] = plane_pair(kDepth);
  cv::imwrite((dir / "left" / "a.png").string(), left);
  cv::imwrite((dir / "right" / "a.png").string(), right);
  std::ofstream(dir / "left" / "b.png") << "broken";
  cv::imwrite((dir / "right" / "b.png").string(), right);
  write_rectified_calibration(dir / "calib.yaml");
  auto maker = StereoCloudMaker::create(load_stereo_calibration(dir / "calib.yaml").value()).value();
  auto source = open_stereo_folder(dir, maker, 100.0);
  ASSERT_TRUE(source) << source.error();
  auto a = source.value()->next();
  ASSERT_TRUE(a) << a.error();
  EXPECT_NEAR(depth_stats(*a.value().cloud).median_z, kDepth, 0.04);
  auto b = source.value()->next();
  ASSERT_FALSE(b);
  EXPECT_THAT(b.error(), HasSubstr("left/b.png"));
  EXPECT_THAT(source.value()->next().error(), HasSubstr("end of input"));
  EXPECT_THAT(open_stereo_folder(dir / "left", maker, 10).error(), HasSubstr("left/ and right/"));
  fs::remove_all(dir.parent_path());
}

}  // namespace
}  // namespace superion::drivers
