#include "superion/recognition/preprocess.h"

#include <gtest/gtest.h>

#include <limits>
#include <random>

#include "recognition_test_support.h"

namespace superion::recognition {
namespace {

using testing::cloud_of;

// A plane at z = 1, side x side samples `spacing` apart from (-0.5, -0.5), plus outliers above it.
Points3f plane_with_outliers(int side, float spacing, int outliers) {
  Points3f points;
  for (int i = 0; i < side; ++i) {
    for (int j = 0; j < side; ++j) points.emplace_back(-0.5F + spacing * i, -0.5F + spacing * j, 1.0F);
  }
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<float> u(-0.5F, 0.5F);
  for (int k = 0; k < outliers; ++k) points.emplace_back(u(rng), u(rng), 1.2F + u(rng) * 0.3F);
  return points;
}

TEST(Preprocess, RemovesNanCropsRangeAndDownsamples) {
  InputCloud cloud = cloud_of(plane_with_outliers(500, 0.002F, 0));
  const float nan = std::numeric_limits<float>::quiet_NaN();
  for (int i = 0; i < 1000; ++i) cloud.push_back(pcl::PointXYZ(nan, nan, nan));
  cloud.push_back(pcl::PointXYZ(0, 0, 0.1F));   // closer than min_range_m
  cloud.push_back(pcl::PointXYZ(0, 0, 10.0F));  // beyond max_range_m
  PreprocessConfig config;
  config.outlier_neighbours = 0;
  PreprocessStats stats;
  const auto out = preprocess(cloud, config, &stats);
  ASSERT_TRUE(out) << out.error();
  EXPECT_EQ(stats.input_points, cloud.size());
  EXPECT_EQ(stats.finite_points, cloud.size() - 1000);
  EXPECT_EQ(stats.in_range_points, 250000U);
  EXPECT_EQ(out.value().size(), 100U * 100U);  // 1 cm voxels over 1 m x 1 m
  for (const auto& p : out.value()) EXPECT_NEAR(p.z(), 1.0F, 1e-5F);
}

TEST(Preprocess, StatisticalFilterRemovesIsolatedOutliers) {
  const Points3f points = plane_with_outliers(100, 0.01F, 100);
  const Points3f kept = remove_statistical_outliers(points, 8, 1.0);
  std::size_t outliers_left = 0;
  for (const auto& p : kept) outliers_left += std::abs(p.z() - 1.0F) > 1e-4F ? 1 : 0;
  EXPECT_EQ(outliers_left, 0U);
  EXPECT_GT(kept.size(), 9900U);  // the plane stays
}

TEST(Preprocess, OrganisedCloudsAreFilteredOnTheirPixelGrid) {
  // A 200 x 150 organised view of a plane 1.5 m away, with 30 pixels thrown 0.4 m towards the camera.
  InputCloud cloud;
  cloud.width = 200;
  cloud.height = 150;
  for (int v = 0; v < 150; ++v) {
    for (int u = 0; u < 200; ++u) {
      const float z = 1.5F;
      cloud.push_back(pcl::PointXYZ((u - 100) / 525.0F * z, (v - 75) / 525.0F * z, z));
    }
  }
  cloud.width = 200;
  cloud.height = 150;
  std::mt19937_64 rng(13);
  std::vector<std::size_t> thrown;
  for (int k = 0; k < 30; ++k) {
    const std::size_t i = static_cast<std::size_t>(rng() % cloud.size());
    cloud.points[i].x *= 0.7F;
    cloud.points[i].y *= 0.7F;
    cloud.points[i].z = 1.1F;
    thrown.push_back(i);
  }
  const auto keep = image_outlier_mask(cloud, 1.0);
  ASSERT_EQ(keep.size(), cloud.size());
  for (const std::size_t i : thrown) EXPECT_EQ(keep[i], 0) << i;
  std::size_t kept = 0;
  for (const auto k : keep) kept += k;
  EXPECT_GT(kept, cloud.size() * 95 / 100);  // the plane stays, less the outliers' neighbours
  const auto out = preprocess(cloud, PreprocessConfig{});
  ASSERT_TRUE(out) << out.error();
  for (const auto& p : out.value()) EXPECT_NEAR(p.z(), 1.5F, 0.05F);  // no voxel pulled far by an outlier
  EXPECT_TRUE(image_outlier_mask(cloud_of({{0, 0, 1}}), 1.0) == std::vector<std::uint8_t>{0});
}

TEST(Preprocess, ClearErrorsForCloudsThatCannotBeProcessed) {
  const PreprocessConfig config;
  const auto empty = preprocess(InputCloud{}, config);
  ASSERT_FALSE(empty);
  EXPECT_NE(empty.error().find("empty"), std::string::npos);

  InputCloud nans;
  const float nan = std::numeric_limits<float>::quiet_NaN();
  for (int i = 0; i < 100; ++i) nans.push_back(pcl::PointXYZ(nan, 0, nan));
  const auto all_nan = preprocess(nans, config);
  ASSERT_FALSE(all_nan);
  EXPECT_NE(all_nan.error().find("no finite point"), std::string::npos);

  const auto single = preprocess(cloud_of({{0, 0, 1}}), config);
  ASSERT_FALSE(single);
  EXPECT_NE(single.error().find("only 1"), std::string::npos);
}

TEST(Preprocess, HugeSpreadIsBoundedByCoarserVoxels) {
  // Two million points spread over a 10 m cube: beyond max_voxels the grid coarsens.
  const Points3f points = testing::random_points(2'000'000, 12, 5.0F);
  PreprocessConfig config;
  config.max_range_m = 20.0;
  config.max_voxels = 100000;
  config.outlier_neighbours = 0;
  PreprocessStats stats;
  const auto out = preprocess(cloud_of(points), config, &stats);
  ASSERT_TRUE(out) << out.error();
  EXPECT_LE(out.value().size(), config.max_voxels);
  EXPECT_GT(stats.voxel_size_used_m, config.voxel_size_m);
}

TEST(Preprocess, SphereCropKeepsOnlyNearbyFinitePoints) {
  InputCloud cloud = cloud_of({{0, 0, 1}, {0.05F, 0, 1}, {0.5F, 0, 1}});
  cloud.push_back(pcl::PointXYZ(std::numeric_limits<float>::quiet_NaN(), 0, 1));
  EXPECT_EQ(finite_points_in_sphere(cloud, {0, 0, 1}, 0.1F).size(), 2U);
}

TEST(PreprocessConfig, ValidateNamesTheBadKey) {
  PreprocessConfig c;
  c.voxel_size_m = -1.0;
  try {
    c.validate();
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("preprocess.voxel_size_m"), std::string::npos);
  }
  c = PreprocessConfig{};
  c.max_range_m = 0.1;  // below min_range_m
  EXPECT_THROW(c.validate(), std::invalid_argument);
}

}  // namespace
}  // namespace superion::recognition
