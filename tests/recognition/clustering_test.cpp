#include "superion/recognition/clustering.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <numeric>

#include "recognition_test_support.h"

namespace superion::recognition {
namespace {

std::vector<int> all_of(const Points3f& points) {
  std::vector<int> all(points.size());
  std::iota(all.begin(), all.end(), 0);
  return all;
}

TEST(Clustering, SeparatesBlobsFartherApartThanACell) {
  Points3f points;
  std::uint64_t seed = 20;
  for (const auto& centre : {Eigen::Vector3f(0, 0, 0), Eigen::Vector3f(1, 0, 0), Eigen::Vector3f(0, 1, 0)}) {
    for (const auto& p : testing::random_points(300, seed++, 0.1F)) points.push_back(centre + p);
  }
  points.emplace_back(5, 5, 0);  // a lone point: below min_size
  const auto clusters = horizontal_clusters(points, all_of(points), Eigen::Vector3d::UnitZ(), 0.05F, 10);
  ASSERT_EQ(clusters.size(), 3U);
  for (const auto& c : clusters) EXPECT_EQ(c.size(), 300U);
}

TEST(Clustering, ConnectsAcrossDiagonalCellsAndFollowsTheVertical) {
  // A diagonal line, points 2.8 cm apart across 5 cm cells, alternately 0 and 0.3 m high: seen
  // from above, one cluster through corner-touching cells.
  Points3f line;
  for (int i = 0; i < 40; ++i) line.emplace_back(0.02F * i, 0.02F * i, 0.3F * static_cast<float>(i % 2));
  EXPECT_EQ(horizontal_clusters(line, all_of(line), Eigen::Vector3d::UnitZ(), 0.05F, 1).size(), 1U);
  // With x as the vertical the cells lie in y-z: two rows 0.3 m apart.
  EXPECT_EQ(horizontal_clusters(line, all_of(line), Eigen::Vector3d::UnitX(), 0.05F, 1).size(), 2U);
}

TEST(Clustering, WorksOnASubsetAndReturnsIndicesIntoTheFullSet) {
  const Points3f points = {{0, 0, 0}, {10, 0, 0}, {0.01F, 0, 0}, {0.02F, 0, 0}};
  const auto clusters = horizontal_clusters(points, {0, 2, 3}, Eigen::Vector3d::UnitZ(), 0.015F, 1);
  ASSERT_EQ(clusters.size(), 1U);
  std::vector<int> c = clusters[0];
  std::sort(c.begin(), c.end());
  EXPECT_EQ(c, (std::vector<int>{0, 2, 3}));
  EXPECT_TRUE(horizontal_clusters(points, {}, Eigen::Vector3d::UnitZ(), 0.01F, 1).empty());
  EXPECT_TRUE(horizontal_clusters(points, {0}, Eigen::Vector3d::Zero(), 0.01F, 1).empty());
}

}  // namespace
}  // namespace superion::recognition
