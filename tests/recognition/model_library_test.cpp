#include "superion/recognition/model_library.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include <unistd.h>

#include "recognition_test_support.h"
#include "superion/recognition/mesh.h"
#include "superion/recognition/ply_io.h"
#include "superion/recognition/project_models.h"

namespace superion::recognition {
namespace {

std::filesystem::path temp_dir(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() / ("superion_models_" + std::to_string(::getpid()) + "_" + name);
  std::filesystem::create_directories(dir);
  return dir;
}

void write(const std::filesystem::path& path, const std::string& text) { std::ofstream(path) << text; }

const char* kValid =
    "id: box\nfile: box.ply\ndiameter_m: 0.374\nsymmetry: discrete\nsymmetry_axis: [0, 0, 1]\nsymmetry_order: 2\n"
    "up_axis: [0, 0, 1]\nT_model_grasp: [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0.1, 0, 0, 0, 1]\n";

TEST(ModelLibrary, ShipsTheThreeProjectTargets) {
  const auto library = ModelLibrary::load(testing::models_dir());
  ASSERT_TRUE(library) << library.error();
  EXPECT_EQ(library.value().ids(), (std::vector<std::string>{"amphora", "toolbox", "waterwheel_bucket"}));
  const auto amphora = library.value().find("amphora");
  ASSERT_NE(amphora, nullptr);
  EXPECT_EQ(amphora->info().symmetry.type, SymmetryType::revolution);
  EXPECT_TRUE(amphora->info().symmetry.axis.isApprox(Eigen::Vector3d::UnitX()));
  EXPECT_NE(amphora->mesh(), nullptr);
  EXPECT_GT(amphora->points().size(), 10000U);
  EXPECT_EQ(library.value().find("toolbox")->info().symmetry.order, 2);
  EXPECT_EQ(library.value().find("waterwheel_bucket")->info().symmetry.type, SymmetryType::none);
  EXPECT_EQ(library.value().find("nothing"), nullptr);
  for (const auto& id : library.value().ids()) {
    EXPECT_LT(std::filesystem::file_size(testing::models_dir() / (id + ".ply")), 1'000'000U);
  }
}

TEST(ModelLibrary, ShippedFilesAreWhatTheGeneratorMakes) {
  for (const auto& m : project_models()) {
    const auto mesh = read_ply(testing::models_dir() / (m.info.id + ".ply"));
    ASSERT_TRUE(mesh) << mesh.error();
    EXPECT_EQ(mesh.value().vertices, m.mesh.vertices) << m.info.id;
    EXPECT_EQ(mesh.value().triangles, m.mesh.triangles) << m.info.id;
    std::ifstream in(testing::models_dir() / (m.info.id + ".yaml"));
    std::stringstream text;
    text << in.rdbuf();
    EXPECT_NE(text.str().find(model_metadata_yaml(m.info, m.info.id + ".ply")), std::string::npos) << m.info.id;
  }
}

TEST(ModelLibrary, MetadataRoundTrips) {
  const auto meta = parse_model_metadata(kValid, "test");
  ASSERT_TRUE(meta) << meta.error();
  const auto again = parse_model_metadata(model_metadata_yaml(meta.value().info, "box.ply"), "again");
  ASSERT_TRUE(again) << again.error();
  EXPECT_EQ(again.value().info.id, "box");
  EXPECT_EQ(again.value().info.symmetry.order, 2);
  EXPECT_TRUE(again.value().info.T_model_grasp.isApprox(meta.value().info.T_model_grasp));
  EXPECT_NEAR(again.value().info.T_model_grasp.translation().z(), 0.1, 1e-12);
}

TEST(ModelLibrary, StrictMetadataNamesWhatIsWrong) {
  const struct {
    std::string text;
    std::string says;
  } cases[] = {
      {std::string(kValid) + "colour: red\n", "unknown key 'colour'"},
      {"id: box\ndiameter_m: 0.3\n", "'file' is missing"},
      {"id: box\nfile: a.ply\ndiameter_m: 0.3\nsymmetry: spherical\n", "symmetry: 'spherical'"},
      {"id: box\nfile: a.ply\ndiameter_m: big\n", "diameter_m: expected a number"},
      {"id: box\nfile: a.ply\ndiameter_m: 0.3\nT_model_grasp: [1, 2, 3]\n", "T_model_grasp: expected a list of 16"},
      {"id: box\nfile: a.ply\ndiameter_m: 0.3\nT_model_grasp: [2, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1]\n",
       "not a rotation"},
      {"id: box\nfile: a.ply\ndiameter_m: 0.3\nsymmetry: discrete\n", "symmetry_order >= 2"},
      {"id: [unclosed\n", "does not parse"},
      {"- a\n- b\n", "expected a map"},
  };
  for (const auto& c : cases) {
    const auto r = parse_model_metadata(c.text, "m.yaml");
    ASSERT_FALSE(r) << c.says;
    EXPECT_NE(r.error().find(c.says), std::string::npos) << r.error();
    EXPECT_NE(r.error().find("m.yaml"), std::string::npos);
  }
}

TEST(ModelLibrary, LoadsAModelFolderAndRefusesBrokenOnes) {
  const auto dir = temp_dir("folder");
  ASSERT_TRUE(write_ply(dir / "box.ply", project_models()[2].mesh));  // the toolbox mesh
  write(dir / "box.yaml", std::string(kValid));
  const auto ok = ModelLibrary::load(dir);
  ASSERT_TRUE(ok) << ok.error();
  EXPECT_EQ(ok.value().size(), 1U);

  write(dir / "twin.yaml", std::string(kValid));  // the same id again
  const auto twice = ModelLibrary::load(dir);
  ASSERT_FALSE(twice);
  EXPECT_NE(twice.error().find("used twice"), std::string::npos);
  std::filesystem::remove(dir / "twin.yaml");

  write(dir / "broken.yaml", "id: broken\nfile: missing.ply\ndiameter_m: 0.3\n");
  const auto broken = ModelLibrary::load(dir);
  ASSERT_FALSE(broken);
  EXPECT_NE(broken.error().find("missing.ply"), std::string::npos);
  std::filesystem::remove_all(dir);
  EXPECT_FALSE(ModelLibrary::load(dir));
}

TEST(ModelLibrary, BareCloudFilesAreViews) {
  const auto dir = temp_dir("bare");
  Mesh points_only;
  points_only.vertices = testing::random_points(400, 4, 0.1F);
  ASSERT_TRUE(write_ply(dir / "scan.ply", points_only));
  const auto model = load_model(dir / "scan.ply");
  ASSERT_TRUE(model) << model.error();
  EXPECT_EQ(model.value().id(), "scan");
  EXPECT_EQ(model.value().info().surface, ModelSurface::view);
  EXPECT_EQ(model.value().mesh(), nullptr);

  write(dir / "garbage.ply", "this is not a model");
  const auto garbage = load_model(dir / "garbage.ply");
  ASSERT_FALSE(garbage);
  EXPECT_NE(garbage.error().find("not a PLY"), std::string::npos);
  write(dir / "garbage.pcd", "# .PCD v.7\nFIELDS x y\nnonsense\n");
  EXPECT_FALSE(load_model(dir / "garbage.pcd"));
  EXPECT_FALSE(load_model(dir / "absent.pcd"));
  std::filesystem::remove_all(dir);
}

TEST(ModelLibrary, AMeshTooLargeToSampleIsRefusedBeforeSampling) {
  // A fuzz find: a 4-vertex PLY whose triangles cover 48.5 m² asked for 1.94 million samples at 5 mm,
  // and the model's k-d tree over them took longer than the fuzzer's 10 s.
  const auto dir = temp_dir("large");
  auto square = [](float side) {
    Mesh m;
    m.vertices = {{0, 0, 0}, {side, 0, 0}, {side, side, 0}, {0, side, 0}};
    m.triangles = {{0, 1, 2}, {0, 2, 3}};
    return m;
  };
  ASSERT_TRUE(write_ply(dir / "deck.ply", square(10.0F)));  // 100 m²: 4 million samples at 5 mm
  const auto refused = load_model(dir / "deck.ply");
  ASSERT_FALSE(refused);
  EXPECT_NE(refused.error().find("sample_spacing_m"), std::string::npos) << refused.error();
  EXPECT_NE(refused.error().find("100 m²"), std::string::npos) << refused.error();
  // With metadata asking for a coarser spacing the same mesh is a model: 100 m² / (0.05 m)² = 40000.
  write(dir / "deck.yaml", "id: deck\nfile: deck.ply\ndiameter_m: 14.15\nsample_spacing_m: 0.05\n");
  const auto coarse = load_model(dir / "deck.yaml");
  ASSERT_TRUE(coarse) << coarse.error();
  EXPECT_NEAR(double(coarse.value().points().size()), 40000.0, 400.0);
  // The project's own targets are far below the bound.
  for (const ProjectModel& m : project_models()) {
    const double samples = surface_area(m.mesh) / (m.info.sample_spacing_m * m.info.sample_spacing_m);
    EXPECT_LT(samples, 0.25 * double(kMaxSurfaceSamples)) << m.info.id << ": " << surface_area(m.mesh) << " m²";
  }
  std::filesystem::remove_all(dir);
}

TEST(ModelLibrary, RowMajorIsometries) {
  const Eigen::Isometry3d T = testing::pose(10, 20, 30, {1, 2, 3});
  const auto back = isometry_from_row_major(row_major(T));
  ASSERT_TRUE(back);
  EXPECT_TRUE(back.value().isApprox(T));
  EXPECT_EQ(row_major(T)[3], 1.0);
  EXPECT_FALSE(isometry_from_row_major({1, 2, 3}));
  std::vector<double> bad = row_major(T);
  bad[15] = 2.0;
  EXPECT_FALSE(isometry_from_row_major(bad));
}

}  // namespace
}  // namespace superion::recognition
