// Cloud folders: PCD and PLY files play in name order; a corrupt file or a cloud without a single
// finite point is an error naming the file, and the next file still comes.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>
#include <unistd.h>

#include <fstream>
#include <limits>

#include "superion/drivers/cloud_source.h"
#include "superion/recognition/pcd_io.h"

namespace superion::drivers {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

TEST(CloudFolder, PlaysPcdAndPlyAndReportsBadFilesByName) {
  const fs::path dir = fs::temp_directory_path() / ("superion_cloud_folder_test_" + std::to_string(getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  recognition::PcdPoints organised;
  organised.width = 3;
  organised.height = 2;
  const float nan = std::numeric_limits<float>::quiet_NaN();
  organised.points = {{0, 0, 1}, {1, 0, 1}, {nan, nan, nan}, {0, 1, 1}, {1, 1, 1}, {2, 1, 1}};
  ASSERT_TRUE(recognition::write_pcd(dir / "a.pcd", organised));
  std::ofstream(dir / "b.pcd") << "# .PCD v0.7\nVERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\nWIDTH 10\n";
  recognition::PcdPoints all_nan;
  all_nan.width = 2;
  all_nan.points = {{nan, nan, nan}, {nan, nan, nan}};
  ASSERT_TRUE(recognition::write_pcd(dir / "c.pcd", all_nan));
  std::ofstream(dir / "d.ply") << "ply\nformat ascii 1.0\nelement vertex 2\nproperty float x\nproperty float y\nproperty float z\n"
                                  "end_header\n0 0 2\n1 1 2\n";
  std::ofstream(dir / "notes.txt") << "not a cloud";

  auto source = open_cloud_folder(dir, 1000.0);
  ASSERT_TRUE(source) << source.error();
  auto a = source.value()->next();
  ASSERT_TRUE(a) << a.error();
  EXPECT_EQ(a.value().cloud->width, 3U);  // organisation kept
  EXPECT_EQ(a.value().cloud->height, 2U);
  EXPECT_EQ(a.value().name, "a.pcd");
  auto b = source.value()->next();
  ASSERT_FALSE(b);
  EXPECT_THAT(b.error(), HasSubstr("b.pcd"));
  auto c = source.value()->next();
  ASSERT_FALSE(c);
  EXPECT_THAT(c.error(), HasSubstr("c.pcd: no finite point"));
  auto d = source.value()->next();
  ASSERT_TRUE(d) << d.error();
  EXPECT_EQ(d.value().cloud->size(), 2U);
  EXPECT_FLOAT_EQ((*d.value().cloud)[1].z, 2.0F);
  EXPECT_THAT(source.value()->next().error(), HasSubstr("end of input"));
  EXPECT_TRUE(source.value()->finished());

  EXPECT_THAT(open_cloud_folder(dir / "absent", 1).error(), HasSubstr("not a folder"));
  EXPECT_THAT(open_cloud_folder(dir, 0).error(), HasSubstr("rate_hz"));
  fs::remove_all(dir);
}

}  // namespace
}  // namespace superion::drivers
