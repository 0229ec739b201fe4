#include "superion/recognition/ply_io.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include <unistd.h>

#include "superion/recognition/mesh_primitives.h"

namespace superion::recognition {
namespace {

std::filesystem::path temp_file(const std::string& name) {
  return std::filesystem::temp_directory_path() / ("superion_ply_" + std::to_string(::getpid()) + "_" + name);
}

TEST(Ply, BinaryRoundTrip) {
  const Mesh box = make_box({0.1, 0.2, 0.3});
  const auto path = temp_file("box.ply");
  ASSERT_TRUE(write_ply(path, box, "test"));
  const auto read = read_ply(path);
  ASSERT_TRUE(read) << read.error();
  EXPECT_EQ(read.value().vertices, box.vertices);
  EXPECT_EQ(read.value().triangles, box.triangles);
  std::filesystem::remove(path);
}

TEST(Ply, AsciiWithExtraPropertiesAndPolygons) {
  const std::string text =
      "ply\nformat ascii 1.0\ncomment a quad\nelement vertex 4\nproperty float x\nproperty float y\n"
      "property float z\nproperty uchar red\nelement face 1\nproperty list uchar int vertex_indices\n"
      "end_header\n0 0 0 255\n1 0 0 255\n1 1 0 255\n0 1 0 255\n4 0 1 2 3\n";
  const auto mesh = parse_ply(text);
  ASSERT_TRUE(mesh) << mesh.error();
  EXPECT_EQ(mesh.value().vertices.size(), 4U);
  EXPECT_EQ(mesh.value().triangles.size(), 2U);  // the quad as a fan
}

TEST(Ply, PointCloudWithoutFaces) {
  const std::string text = "ply\nformat ascii 1.0\nelement vertex 2\nproperty double x\nproperty double y\n"
                           "property double z\nend_header\n1 2 3\n4 5 6\n";
  const auto mesh = parse_ply(text);
  ASSERT_TRUE(mesh) << mesh.error();
  EXPECT_TRUE(mesh.value().triangles.empty());
  EXPECT_FLOAT_EQ(mesh.value().vertices[1].z(), 6.0F);
}

TEST(Ply, MalformedFilesAreErrorsThatSayWhy) {
  const std::string header = "ply\nformat ascii 1.0\nelement vertex 2\nproperty float x\nproperty float y\n"
                             "property float z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n";
  const struct {
    std::string text;
    std::string says;
  } cases[] = {
      {"hello", "not a PLY"},
      {"ply\nformat binary_big_endian 1.0\nelement vertex 1\nproperty float x\nend_header\n", "unsupported format"},
      {"ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nproperty float y\nend_header\n0 0\n", "lacks x, y or z"},
      {header + "0 0 0\n1 1 1\n3 0 1 7\n", "refers to vertex 7"},
      {header + "0 0 0\n1 1\n", "ends early"},
      {"ply\nformat ascii 1.0\nelement vertex 1\nproperty quaternion x\nend_header\n", "unknown property type"},
      {"ply\nformat ascii 1.0\nelement vertex -3\nend_header\n", "bad element"},
      {"ply\nformat binary_little_endian 1.0\nelement vertex 1000000\nproperty float x\nproperty float y\n"
       "property float z\nend_header\n\x01\x02",
       "ends early"},
      // A list whose count is a float NaN, and a double coordinate beyond float's range (found by
      // fuzzing: both were undefined casts).
      {"ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nproperty float y\nproperty float z\n"
       "element face 1\nproperty list float int vertex_indices\nend_header\n0 0 0\nnan 0 0 0\n",
       "list in element 'face' #0 is malformed"},
      {"ply\nformat ascii 1.0\nelement vertex 1\nproperty double x\nproperty double y\nproperty double z\n"
       "end_header\n1e300 0 0\n",
       "not a finite float"},
  };
  for (const auto& c : cases) {
    const auto r = parse_ply(c.text);
    ASSERT_FALSE(r) << c.says;
    EXPECT_NE(r.error().find(c.says), std::string::npos) << r.error();
  }
  EXPECT_FALSE(read_ply("/nonexistent/file.ply"));
}

}  // namespace
}  // namespace superion::recognition
