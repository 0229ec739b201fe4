// The simulated world: the camera sees the target where the geometry says it is, the underwater
// look attenuates with range, and the vehicle follows commands, drifts with the current and stops
// on a stale command. SUPERION_SIM_DUMP=folder writes the rendered frames as PNG for a look.
#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <cstdlib>

#include "superion/sim/seabed_world.h"
#include "superion/sim/underwater_camera.h"
#include "superion/sim/vehicle_model.h"

namespace superion::sim {
namespace {

// A camera looking straight down from `altitude` above the point (north, east).
Eigen::Isometry3d down_camera(const SeabedWorld& world, double north, double east, double altitude, double yaw = 0) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  // camera x = east-ish, y = south-ish rotated by yaw, z = down
  Eigen::Matrix3d R;
  R << 0, -1, 0, 1, 0, 0, 0, 0, 1;  // columns: camera x -> world east, camera y -> world south, z -> down
  T.linear() = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix() * R;
  T.translation() = Eigen::Vector3d{north, east, world.config().depth_m - altitude};
  return T;
}

// One world for every test: building the 4096 px texture is the slow part.
const SeabedWorld& shared_world() {
  static const SeabedWorld world{SeabedWorldConfig{}};
  return world;
}

void dump(const std::string& name, const cv::Mat& image) {
  if (const char* dir = std::getenv("SUPERION_SIM_DUMP"); dir != nullptr) cv::imwrite(std::string{dir} + "/" + name, image);
}

double edge_density(const cv::Mat& bgr, const cv::Rect& roi) {
  cv::Mat grey, edges;
  cv::cvtColor(bgr(roi), grey, cv::COLOR_BGR2GRAY);
  cv::Canny(grey, edges, 60, 120);
  return cv::countNonZero(edges) / static_cast<double>(roi.area());
}

TEST(SimCamera, TheTargetIsWhereItsProjectedCornersSay) {
  const SeabedWorld& world = shared_world();
  UnderwaterCamera camera{UnderwaterCameraConfig{}, world};
  const CameraFrame f = camera.render(down_camera(world, 0.0, 0.0, 3.0));
  dump("sim_top.png", f.image);
  ASSERT_TRUE(f.target_in_view);
  std::vector<cv::Point> quad;
  for (const auto& c : f.target_corners) quad.emplace_back(static_cast<int>(c.x), static_cast<int>(c.y));
  const cv::Rect box = cv::boundingRect(quad) & cv::Rect(0, 0, 640, 480);
  ASSERT_GT(box.area(), 10000);  // 0.9 x 0.6 m from 3 m is ~170 x 110 px
  // The target's face is far busier than the sand around it.
  const cv::Rect inner(box.x + box.width / 4, box.y + box.height / 4, box.width / 2, box.height / 2);
  const cv::Rect sand(10, 10, 100, 100);
  EXPECT_GT(edge_density(f.image, inner), 3 * edge_density(f.image, sand));
}

TEST(SimCamera, FartherSeabedIsDimmerAndBluer) {
  const SeabedWorld& world = shared_world();
  UnderwaterCameraConfig cfg;
  cfg.noise_sigma = 0;
  cfg.marine_snow_particles = 0;
  UnderwaterCamera camera{cfg, world};
  const cv::Mat near = camera.render(down_camera(world, 4.0, 4.0, 2.0)).image;
  const cv::Mat far = camera.render(down_camera(world, 4.0, 4.0, 9.0)).image;
  dump("sim_near.png", near);
  dump("sim_far.png", far);
  const cv::Scalar n = cv::mean(near), f = cv::mean(far);
  EXPECT_LT(f[2], n[2] * 0.5) << "red is absorbed with range";
  EXPECT_GT(f[0] / std::max(1.0, f[2]), n[0] / std::max(1.0, n[2])) << "the far view is bluer";
}

TEST(SimCamera, TargetOutOfViewIsReported) {
  const SeabedWorld& world = shared_world();
  UnderwaterCamera camera{UnderwaterCameraConfig{}, world};
  EXPECT_FALSE(camera.render(down_camera(world, 5.0, 5.0, 3.0)).target_in_view);
}

TEST(SimWorld, BadConfigurationNamesTheKey) {
  SeabedWorldConfig c;
  c.depth_m = -1;
  try {
    c.validate();
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string{e.what()}.find("sim.seabed.depth_m"), std::string::npos);
  }
}

TEST(SimVehicle, FollowsACommandWithAFirstOrderLag) {
  VehicleModelConfig cfg;
  VehicleModel v{cfg, Eigen::Isometry3d::Identity()};
  Twist6 cmd = Twist6::Zero();
  cmd[0] = 0.5;
  double t = 0;
  for (int i = 0; i < 100; ++i, t += 0.01) {  // 1 s = one time constant of surge
    v.command(cmd, t);
    v.step(0.01, t);
  }
  EXPECT_NEAR(v.velocity()[0], 0.5 * (1 - std::exp(-1.0)), 0.01);
  EXPECT_GT(v.T_world_robot().translation().x(), 0.1);
}

TEST(SimVehicle, AStaleCommandIsRefusedAndTheVehicleStops) {
  VehicleModelConfig cfg;
  cfg.command_timeout_s = 0.3;
  VehicleModel v{cfg, Eigen::Isometry3d::Identity()};
  Twist6 cmd = Twist6::Zero();
  cmd[1] = 0.4;
  v.command(cmd, 0.0);
  double t = 0;
  for (; t < 0.25; t += 0.01) v.step(0.01, t);
  EXPECT_GT(v.velocity()[1], 0.05);
  EXPECT_FALSE(v.command_is_stale(t));
  for (; t < 6.0; t += 0.01) v.step(0.01, t);  // no new command
  EXPECT_TRUE(v.command_is_stale(t));
  EXPECT_LT(std::abs(v.velocity()[1]), 1e-3);
  // A command stamped long ago is stale on arrival.
  v.command(cmd, t - 1.0);
  v.step(0.01, t);
  EXPECT_LT(std::abs(v.velocity()[1]), 1e-3);
}

TEST(SimVehicle, DriftsWithTheCurrentAndIgnoresNonFiniteCommands) {
  VehicleModelConfig cfg;
  cfg.current_world_m_s = {0.0, 0.1, 0.0};
  VehicleModel v{cfg, Eigen::Isometry3d::Identity()};
  Twist6 bad = Twist6::Zero();
  bad[0] = std::nan("");
  v.command(bad, 0);
  for (double t = 0; t < 10; t += 0.05) v.step(0.05, t);
  EXPECT_NEAR(v.T_world_robot().translation().y(), 1.0, 0.06);
  EXPECT_NEAR(v.T_world_robot().translation().x(), 0.0, 1e-9);
}

TEST(SimVehicle, AYawDisturbanceTurnsItUnlessCountered) {
  VehicleModelConfig cfg;
  cfg.yaw_disturbance_rad_s = 0.05;
  const auto yaw = [](const VehicleModel& v) {
    const Eigen::Vector3d x = v.T_world_robot().linear().col(0);
    return std::atan2(x.y(), x.x());
  };
  VehicleModel drifting{cfg, Eigen::Isometry3d::Identity()};
  for (double t = 0; t < 10; t += 0.05) drifting.step(0.05, t);
  EXPECT_NEAR(yaw(drifting), 0.5, 1e-6);  // to starboard (NED: about down)
  EXPECT_NEAR(drifting.T_world_robot().translation().norm(), 0.0, 1e-9);
  // A yaw-rate command of the opposite sign holds the heading once the lag has settled.
  VehicleModel countered{cfg, Eigen::Isometry3d::Identity()};
  Twist6 cmd = Twist6::Zero();
  cmd[5] = -0.05;
  for (double t = 0; t < 10; t += 0.05) {
    countered.command(cmd, t);
    countered.step(0.05, t);
  }
  EXPECT_NEAR(yaw(countered), 0.05 * 0.8, 0.01);  // what the 0.8 s lag let through
  cfg.yaw_disturbance_rad_s = 1.0;
  EXPECT_THROW(cfg.validate(), std::invalid_argument);
  cfg.yaw_disturbance_rad_s = std::nan("");
  EXPECT_THROW(cfg.validate(), std::invalid_argument);
}

}  // namespace
}  // namespace superion::sim
