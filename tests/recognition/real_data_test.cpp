// Recognition on the public PCL clouds in ../shared/data/pcl (SOURCE.md there), skipped when the
// data folder is absent.
#include <gtest/gtest.h>

#include "data_dir.h"
#include "recognition_test_support.h"
#include "superion/recognition/cloud_io.h"
#include "superion/recognition/detector.h"
#include "superion/recognition/icp.h"
#include "superion/recognition/kdtree.h"
#include "superion/recognition/model_library.h"
#include "superion/recognition/pose_error.h"
#include "superion/recognition/rectify.h"
#include "superion/recognition/tracker.h"

namespace superion::recognition {
namespace {

// milk.pcd is cut out of milk_cartoon_all_small_clorox.pcd: every model point is a scene point,
// so the true T_scene_model is the identity.
TEST(RealData, MilkModelIsPartOfTheScene) {
  SUPERION_REQUIRE_DATA(model_path, "pcl/milk.pcd");
  SUPERION_REQUIRE_DATA(scene_path, "pcl/milk_cartoon_all_small_clorox.pcd");
  const auto model = load_cloud(model_path);
  const auto scene = load_cloud(scene_path);
  ASSERT_TRUE(model && scene);
  const Points3f scene_points = cloud_points(*scene.value());
  const KdTree3f tree(scene_points);
  std::size_t coincident = 0;
  for (const auto& p : cloud_points(*model.value())) {
    int j = 0;
    float d2 = 0.0F;
    coincident += tree.nearest(p, 1e-4F, j, d2) ? 1 : 0;
  }
  EXPECT_EQ(coincident, 13704U);
}

struct MilkCase {
  std::shared_ptr<const TargetModel> model;
  std::shared_ptr<InputCloud> scene;
  Eigen::Isometry3d T_robot_sensor;
};

// The model moved by T_moved_model (to make the search do some work), the scene, and a mount
// that levels the table (the dataset gives none).
MilkCase milk_case(const std::filesystem::path& model_path, const std::filesystem::path& scene_path,
                   const Eigen::Isometry3d& T_moved_model) {
  MilkCase c;
  const auto model_cloud = load_cloud(model_path);
  const auto scene = load_cloud(scene_path);
  EXPECT_TRUE(model_cloud && scene);
  c.scene = scene.value();
  const auto mount = estimate_T_robot_sensor(cloud_points(*c.scene));
  EXPECT_TRUE(mount) << mount.error();
  c.T_robot_sensor = mount.value();
  ModelInfo info;
  info.id = "milk";
  info.surface = ModelSurface::view;
  Points3f moved = cloud_points(*model_cloud.value());
  transform_points(moved, T_moved_model);
  auto model = TargetModel::create(info, moved);
  EXPECT_TRUE(model) << model.error();
  c.model = std::make_shared<const TargetModel>(std::move(model).value());
  return c;
}

TEST(RealData, MilkFoundInTheTableScene) {
  SUPERION_REQUIRE_DATA(model_path, "pcl/milk.pcd");
  SUPERION_REQUIRE_DATA(scene_path, "pcl/milk_cartoon_all_small_clorox.pcd");
  const MilkCase c = milk_case(model_path, scene_path, Eigen::Isometry3d::Identity());
  RecognizerConfig config;
  config.T_robot_sensor = c.T_robot_sensor;
  const Detector detector(c.model, config);
  const auto d = detector.detect(*c.scene, config.T_robot_sensor);
  ASSERT_TRUE(d) << d.error();
  EXPECT_TRUE(d.value().found) << d.value().reason;
  EXPECT_TRUE(d.value().seabed.found);  // the table, levelled
  const PoseError e = pose_error(d.value().T_sensor_model, Eigen::Isometry3d::Identity(), Symmetry{});
  EXPECT_LT(e.translation_m, 0.01);
  EXPECT_LT(e.rotation_deg, 3.0);
}

TEST(RealData, MilkFoundAfterTheModelIsTurnedAndMoved) {
  SUPERION_REQUIRE_DATA(model_path, "pcl/milk.pcd");
  SUPERION_REQUIRE_DATA(scene_path, "pcl/milk_cartoon_all_small_clorox.pcd");
  // Turn the model 100 degrees about the table's vertical through its centroid, shift it 0.4 m.
  const MilkCase level = milk_case(model_path, scene_path, Eigen::Isometry3d::Identity());
  const Eigen::Vector3d up = level.T_robot_sensor.rotation().transpose() * Eigen::Vector3d::UnitZ();
  const Eigen::Vector3d centre = level.model->centroid().cast<double>();
  Eigen::Isometry3d T_moved_model = Eigen::Isometry3d::Identity();
  T_moved_model.linear() = Eigen::AngleAxisd(100.0 * 3.14159265358979 / 180.0, up).toRotationMatrix();
  T_moved_model.translation() = centre - T_moved_model.linear() * centre + Eigen::Vector3d(0.4, 0.1, -0.2);
  const MilkCase c = milk_case(model_path, scene_path, T_moved_model);
  RecognizerConfig config;
  config.T_robot_sensor = c.T_robot_sensor;
  const Detector detector(c.model, config);
  const auto d = detector.detect(*c.scene, config.T_robot_sensor);
  ASSERT_TRUE(d) << d.error();
  EXPECT_TRUE(d.value().found) << d.value().reason;
  const PoseError e = pose_error(d.value().T_sensor_model, T_moved_model.inverse(), Symmetry{});
  EXPECT_LT(e.translation_m, 0.01);
  EXPECT_LT(e.rotation_deg, 3.0);

  // And tracking holds it from a pose 2 cm and 4 degrees off.
  const Tracker tracker(c.model, config);
  const TrackStep step = tracker.track(*c.scene, T_moved_model.inverse() * testing::pose(0, 2, 4, {0.02, 0, 0.01}));
  EXPECT_TRUE(step.ok) << step.reason;
  EXPECT_LT(pose_error(step.T_sensor_model, T_moved_model.inverse(), Symmetry{}).translation_m, 0.005);
}

// chef.pcd in rs1.pcd (UWA-style cluttered pile, no floor). The chef model is another view: only
// about a third of it overlaps the scene (PCL's tutorial reports 1422 of 3432 inliers), so the
// acceptance is relaxed, and the pile needs finer voxels, thinner slices and candidates cut from
// touching objects. The scanner is level with its y axis down. PCL's alignment_prerejective
// tutorial finds the chef at t = (-0.120, 0.055, 0.076).
TEST(RealData, ChefFoundInTheClutteredPile) {
  SUPERION_REQUIRE_DATA(model_path, "pcl/chef.pcd");
  SUPERION_REQUIRE_DATA(scene_path, "pcl/rs1.pcd");
  const auto model_cloud = load_cloud(model_path);
  const auto scene = load_cloud(scene_path);
  ASSERT_TRUE(model_cloud && scene);
  ModelInfo info;
  info.id = "chef";
  info.surface = ModelSurface::view;
  info.up_axis = Eigen::Vector3d::UnitX();  // the statue lies along x in its file, head at +x
  auto created = TargetModel::create(info, cloud_points(*model_cloud.value()));
  ASSERT_TRUE(created) << created.error();
  const auto model = std::make_shared<const TargetModel>(std::move(created).value());

  RecognizerConfig config;
  config.T_robot_sensor.linear() << 0, 0, 1, -1, 0, 0, 0, -1, 0;  // robot x = optical z, z up = -y
  config.preprocess.voxel_size_m = 0.005;
  config.slices.slice_height_m = 0.05;
  config.slices.slice_step_m = 0.025;
  config.slices.min_points_per_slice = 30;
  config.detection.cluster_tolerance_m = 0.008;
  config.detection.max_candidates = 16;
  config.detection.candidate_cell_factor = 0.3;
  config.detection.candidate_merge_factor = 0.15;
  config.detection.yaw_seeds = 24;
  config.detection.coarse_survivors = 48;
  config.detection.coarse_icp.initial_correspondence_distance_m = 0.04;
  config.detection.coarse_icp.final_correspondence_distance_m = 0.01;
  config.detection.coarse_icp.inlier_distance_m = 0.008;
  config.detection.fine_icp.initial_correspondence_distance_m = 0.015;
  config.detection.fine_icp.final_correspondence_distance_m = 0.008;
  config.detection.fine_icp.inlier_distance_m = 0.005;
  config.acceptance.max_fitness_m = 0.005;
  config.acceptance.min_inlier_ratio = 0.25;
  config.validate();
  const Detector detector(model, config);
  const auto d = detector.detect(*scene.value(), config.T_robot_sensor);
  ASSERT_TRUE(d) << d.error();
  EXPECT_TRUE(d.value().found) << d.value().reason;
  EXPECT_LT((d.value().T_sensor_model.translation() - Eigen::Vector3d(-0.120, 0.055, 0.076)).norm(), 0.02);
  EXPECT_LT(d.value().registration.fitness_m, 0.005);
}

// bun0 and bun4 are the clouds of PCL's own ICP tests.
TEST(RealData, IcpRecoversAKnownMotionOfTheBunnyAndAlignsBun4ToBun0) {
  SUPERION_REQUIRE_DATA(bun0_path, "pcl/bun0.pcd");
  SUPERION_REQUIRE_DATA(bun4_path, "pcl/bun4.pcd");
  const auto bun0 = load_cloud(bun0_path);
  const auto bun4 = load_cloud(bun4_path);
  ASSERT_TRUE(bun0 && bun4);
  ModelInfo info;
  info.id = "bun0";
  info.surface = ModelSurface::view;
  const auto model = TargetModel::create(info, cloud_points(*bun0.value()));
  ASSERT_TRUE(model) << model.error();
  const Eigen::Isometry3d T_true = testing::pose(5, -4, 8, {0.01, -0.008, 0.005});
  const RegistrationTarget moved(transformed(model.value().points(), T_true));
  IcpConfig config;
  config.initial_correspondence_distance_m = 0.03;
  config.final_correspondence_distance_m = 0.005;
  config.inlier_distance_m = 0.003;
  config.max_iterations = 60;
  const RegistrationResult r = align_icp(model.value().points(), model.value().normals(), moved,
                                         Eigen::Isometry3d::Identity(), config);
  const PoseError e = pose_error(r.T_target_source, T_true, Symmetry{});
  EXPECT_LT(e.translation_m, 0.001);
  EXPECT_LT(e.rotation_deg, 0.5);

  // bun4 is another scan: no truth, but the fit improves and most of it overlaps bun0.
  const RegistrationTarget target(cloud_points(*bun0.value()));
  const Points3f source = cloud_points(*bun4.value());
  config.metric = IcpMetric::point_to_point;
  const FitQuality before = evaluate_fit(source, target, Eigen::Isometry3d::Identity(), 0.005, 0.003);
  const RegistrationResult aligned = align_icp(source, {}, target, Eigen::Isometry3d::Identity(), config);
  EXPECT_GT(aligned.inlier_ratio, before.inlier_ratio + 0.1) << "before " << before.inlier_ratio;
  EXPECT_LT(aligned.fitness_m, 0.003);
}

}  // namespace
}  // namespace superion::recognition
