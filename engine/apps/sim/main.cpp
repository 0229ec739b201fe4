// superion-sim: the simulated world on the bus, with the topics of real hardware. The AUV: a
// vehicle that follows rt/superion/auv/cmd_vel (refusing commands older than its timeout), its
// downward camera over a textured seabed with a target, its altimeter and navigation. Commands
// come as TwistStamped on rt/superion/auv/cmd_vel or as COLA2 body velocity requests on
// rt/superion/auv/controller/body_velocity_req. The H-ROV:
// stereo-like clouds of a library model on the seabed, and navigation. Ground truth for tests and
// the demo goes on rt/superion/sim/*.
#include <CLI/CLI.hpp>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>
#include <spdlog/spdlog.h>

#include <malloc.h>

#include <atomic>
#include <chrono>
#include <csignal>
#include <iostream>
#include <thread>

#include "superion/recognition/model_library.h"
#include "superion/recognition/synthetic_scene.h"
#include "superion/servo/camera_intrinsics.h"
#include "superion/servo/ibvs_config.h"
#include "superion/sim/seabed_world.h"
#include "superion/sim/underwater_camera.h"
#include "superion/sim/vehicle_model.h"
#include "superion/transport/cloud_conversions.h"
#include "superion/transport/dds_config.h"
#include "superion/transport/image_conversions.h"
#include "superion/transport/participant.h"
#include "superion/transport/reader.h"
#include "superion/transport/stamps.h"
#include "superion/transport/topics.h"
#include "superion/transport/writer.h"

namespace {

using namespace superion;
using Clock = std::chrono::steady_clock;

std::atomic<bool> g_stop{false};
void on_signal(int) { g_stop = true; }

using transport::to_time_msg;
using transport::to_pose_msg;
std::int64_t wall_ns() { return transport::now_ns(); }

struct Options {
  int domain = 0;
  bool auv = true;
  bool hrov = true;
  double camera_rate_hz = 10;
  double cloud_rate_hz = 2;
  double command_timeout_s = 0.5;
  double start_north_m = 0.9;     // AUV start, relative to the target
  double start_east_m = -0.7;
  double start_altitude_m = 3.2;
  double start_yaw_deg = 20;
  double current_east_m_s = 0.0;
  double yaw_drift_deg_s = 0.0;
  std::string models_dir = "models";
  std::string model = "amphora";
  std::uint64_t seed = 1;
};

void run_auv(const Options& o, transport::Participant& p) {
  sim::SeabedWorldConfig wc;
  wc.seed = o.seed;
  const sim::SeabedWorld world(wc);
  const servo::CameraIntrinsics k;  // the servo's defaults: the engine's configuration matches them
  sim::UnderwaterCameraConfig cc;
  cc.width = k.width_px;
  cc.height = k.height_px;
  cc.fx = k.fx_px;
  cc.fy = k.fy_px;
  cc.cx = k.cx_px;
  cc.cy = k.cy_px;
  cc.seed = o.seed + 1;
  sim::UnderwaterCamera camera(cc, world);
  const Eigen::Isometry3d T_robot_camera = servo::IbvsConfig::downward_default_mount();
  sim::VehicleModelConfig vc;
  vc.command_timeout_s = o.command_timeout_s;
  vc.current_world_m_s = {0.0, o.current_east_m_s, 0.0};
  vc.yaw_disturbance_rad_s = o.yaw_drift_deg_s * M_PI / 180.0;
  Eigen::Isometry3d start = Eigen::Isometry3d::Identity();
  start.linear() = Eigen::AngleAxisd(o.start_yaw_deg * M_PI / 180.0, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  // Place the robot so that its camera (not its origin) has the requested offset from the target.
  const Eigen::Vector3d target = world.T_world_target().translation();
  const Eigen::Vector3d cam_offset = start.linear() * T_robot_camera.translation();
  start.translation() = Eigen::Vector3d{target.x() + o.start_north_m, target.y() + o.start_east_m, wc.depth_m - o.start_altitude_m} -
                        Eigen::Vector3d{cam_offset.x(), cam_offset.y(), 0.0};
  sim::VehicleModel vehicle(vc, start);

  transport::Writer<msg::Image> image_writer(p, transport::topics::kAuvImage, transport::Qos::sensor(2));
  transport::Writer<msg::VehicleNavigation> nav_writer(p, transport::topics::kAuvNavigation, transport::Qos::sensor(2));
  transport::Writer<msg::Range> altitude_writer(p, transport::topics::kAuvAltitude, transport::Qos::sensor(2));
  transport::Writer<msg::TrackState> truth_writer(p, "rt/superion/sim/auv_target", transport::Qos::sensor(2));
  // The vehicle takes either form of command: a stamped twist, or a COLA2 body velocity request
  // (a disabled axis holds zero: the simulated vehicle has no other controller).
  transport::Reader<msg::TwistStamped> cmd_reader(p, transport::topics::kAuvVelocityCommand, transport::Qos::sensor(4));
  transport::Reader<msg::BodyVelocityReq> cola2_reader(p, transport::topics::kAuvBodyVelocityRequest, transport::Qos::sensor(4));
  std::vector<transport::Sample<msg::BodyVelocityReq>> requests;

  const double physics_dt = 0.02;
  const auto start_time = Clock::now();
  double next_camera = 0, next_nav = 0;
  std::vector<transport::Sample<msg::TwistStamped>> cmds;
  std::uint64_t steps = 0, iterations = 0;
  while (!g_stop) {
    const double t = std::chrono::duration<double>(Clock::now() - start_time).count();
    const double now_wall = static_cast<double>(wall_ns()) * 1e-9;
    cmds.clear();
    cmd_reader.take(cmds);
    for (const auto& c : cmds) {
      const auto& tw = c.data.twist;
      sim::Twist6 v;
      v << tw.linear.x, tw.linear.y, tw.linear.z, tw.angular.x, tw.angular.y, tw.angular.z;
      const double stamp = c.data.header.stamp.sec + c.data.header.stamp.nanosec * 1e-9;
      vehicle.command(v, stamp);
    }
    requests.clear();
    cola2_reader.take(requests);
    for (const auto& r : requests) {
      const auto& tw = r.data.twist;
      const auto& d = r.data.disable_axis;
      sim::Twist6 v;
      v << (d.x ? 0.0 : tw.linear.x), (d.y ? 0.0 : tw.linear.y), (d.z ? 0.0 : tw.linear.z), (d.roll ? 0.0 : tw.angular.x),
          (d.pitch ? 0.0 : tw.angular.y), (d.yaw ? 0.0 : tw.angular.z);
      vehicle.command(v, r.data.header.stamp.sec + r.data.header.stamp.nanosec * 1e-9);
    }
    // The physics keeps up with the wall clock: the steps a slow iteration (a slow render on a
    // busy or instrumented build) missed are made up here, cheaply, so that the vehicle's motion
    // (and its stop on stale commands) stays in real time; the camera drops frames instead.
    do {
      vehicle.step(physics_dt, now_wall);
      ++steps;
    } while (static_cast<double>(steps) * physics_dt < t);
    if (t >= next_nav) {
      next_nav = std::max(next_nav + 0.1, t);
      const std::int64_t ns = wall_ns();
      msg::VehicleNavigation nav;
      nav.header = {to_time_msg(ns), "world_ned"};
      nav.vehicle = "sim-auv";
      nav.pose = to_pose_msg(vehicle.T_world_robot());
      nav.altitude_m = static_cast<float>(wc.depth_m - vehicle.T_world_robot().translation().z());
      const auto& v = vehicle.velocity();
      nav.velocity.linear = {v[0], v[1], v[2]};
      nav.velocity.angular = {v[3], v[4], v[5]};
      nav_writer.write(nav);
      msg::Range r;
      r.header = {to_time_msg(ns), "altimeter"};
      r.radiation_type = msg::Range::kUltrasound;
      r.field_of_view = 0.1F;
      r.min_range = 0.2F;
      r.max_range = 50.0F;
      r.range = nav.altitude_m;
      altitude_writer.write(r);
    }
    if (t >= next_camera) {
      next_camera = std::max(next_camera + 1.0 / o.camera_rate_hz, t);  // late: no burst of catch-up frames
      const sim::CameraFrame f = camera.render(vehicle.T_world_robot() * T_robot_camera);
      const std::int64_t ns = wall_ns();
      const msg::Header h{to_time_msg(ns), "camera"};
      if (auto image = transport::to_image_msg(f.image, h, "bgr8")) image_writer.write(image.value());
      msg::TrackState truth;  // the true corners, stamped like the frame they belong to
      truth.header = h;
      truth.mode = f.target_in_view ? msg::TrackMode::track : msg::TrackMode::lost;
      for (std::size_t i = 0; i < 4; ++i) {
        truth.corners[i] = {static_cast<float>(f.target_corners[i].x), static_cast<float>(f.target_corners[i].y)};
      }
      truth.image_width = static_cast<std::uint32_t>(cc.width);
      truth.image_height = static_cast<std::uint32_t>(cc.height);
      truth_writer.write(truth);
    }
    if (++iterations % 500 == 0 && vehicle.command_is_stale(now_wall)) spdlog::debug("sim AUV: no fresh command, holding still");
    std::this_thread::sleep_until(start_time + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(steps * physics_dt)));
  }
}

void run_hrov(const Options& o, transport::Participant& p) {
  auto library = recognition::ModelLibrary::load(o.models_dir);
  if (!library) {
    spdlog::error("sim H-ROV: {}", library.error());
    return;
  }
  auto model = library.value().find(o.model);
  if (!model) {
    spdlog::error("sim H-ROV: model '{}' is not in {}", o.model, o.models_dir);
    return;
  }
  recognition::SceneConfig sc;
  sc.robot_frame = recognition::RobotFrameConvention::z_down;  // the marine convention, as the AUV
  recognition::SequenceConfig seq;
  seq.frames = 24;
  auto frames = recognition::generate_sequence(*model, sc, seq, o.seed);
  if (!frames) {
    spdlog::error("sim H-ROV: {}", frames.error());
    return;
  }
  transport::Writer<msg::PointCloud2> cloud_writer(p, transport::topics::kHrovCloud, transport::Qos::sensor(2));
  transport::Writer<msg::VehicleNavigation> nav_writer(p, transport::topics::kHrovNavigation, transport::Qos::sensor(2));
  transport::Writer<msg::PoseStamped> truth_writer(p, "rt/superion/sim/hrov_target", transport::Qos::state());
  std::size_t i = 0;
  auto next = Clock::now();
  while (!g_stop) {
    const auto& scene = frames.value()[i++ % frames.value().size()];
    const std::int64_t ns = wall_ns();
    msg::VehicleNavigation nav;
    nav.header = {to_time_msg(ns), "world"};
    nav.vehicle = "sim-hrov";
    nav.pose = to_pose_msg(scene.T_world_robot);
    nav_writer.write(nav);
    // The cloud goes out in the robot frame (the stereo head's mount applied here), so that the
    // engine's T_robot_sensor is the identity whatever mount the scene generator drew.
    pcl::PointCloud<pcl::PointXYZ> in_robot(scene.cloud->width, scene.cloud->height);
    const Eigen::Isometry3f T = scene.T_robot_sensor.cast<float>();
    for (std::size_t k = 0; k < scene.cloud->size(); ++k) {
      const auto& q = (*scene.cloud)[k];
      const Eigen::Vector3f r = T * Eigen::Vector3f{q.x, q.y, q.z};  // NaN stays NaN
      in_robot[k] = pcl::PointXYZ{r.x(), r.y(), r.z()};
    }
    in_robot.is_dense = false;
    cloud_writer.write(transport::to_cloud_msg(in_robot, {to_time_msg(ns), "base_link"}));
    truth_writer.write({{to_time_msg(ns), "world"}, to_pose_msg(scene.T_world_model)});
    next += std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(1.0 / o.cloud_rate_hz));
    while (!g_stop && Clock::now() < next) std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
}

}  // namespace

int main(int argc, char** argv) {
  // As a camera driver with its own buffers would: the frame's message and DDS's copy of it reuse
  // memory that stays mapped instead of fresh pages (a 640x480 frame's first touch costs 2-4 ms of
  // page faults here, which would count in the engine's frame -> command latency; docs/engine.md).
  mallopt(M_MMAP_THRESHOLD, 64 << 20);
  mallopt(M_TRIM_THRESHOLD, 512 << 20);
  CLI::App app{"superion-sim: the simulated AUV and H-ROV on the bus"};
  Options o;
  int domain = -1;
  bool no_auv = false, no_hrov = false;
  app.add_option("-d,--domain", domain, "DDS domain id (default: SUPERION_DOMAIN_ID, else 0)")->check(CLI::Range(0, 232));
  app.add_flag("--no-auv", no_auv, "do not simulate the AUV");
  app.add_flag("--no-hrov", no_hrov, "do not simulate the H-ROV");
  app.add_option("--camera-rate", o.camera_rate_hz, "AUV camera frames per second")->check(CLI::Range(0.5, 60.0));
  app.add_option("--cloud-rate", o.cloud_rate_hz, "H-ROV clouds per second")->check(CLI::Range(0.1, 30.0));
  app.add_option("--command-timeout", o.command_timeout_s, "the vehicle refuses velocity commands older than this (s)")
      ->check(CLI::Range(0.05, 10.0));
  app.add_option("--start-north", o.start_north_m, "AUV camera start offset from the target, north (m)");
  app.add_option("--start-east", o.start_east_m, "AUV camera start offset from the target, east (m)");
  app.add_option("--start-altitude", o.start_altitude_m, "AUV start altitude (m)")->check(CLI::Range(0.5, 30.0));
  app.add_option("--start-yaw", o.start_yaw_deg, "AUV start heading (deg)");
  app.add_option("--current-east", o.current_east_m_s, "ocean current towards east (m/s)")->check(CLI::Range(-1.0, 1.0));
  app.add_option("--yaw-drift", o.yaw_drift_deg_s, "a steady yaw disturbance the vehicle must counter (deg/s, + to starboard)")
      ->check(CLI::Range(-20.0, 20.0));
  app.add_option("--models-dir", o.models_dir, "model library folder")->capture_default_str();
  app.add_option("--model", o.model, "the H-ROV's target model")->capture_default_str();
  app.add_option("--seed", o.seed, "world seed");
  CLI11_PARSE(app, argc, argv);
  o.auv = !no_auv;
  o.hrov = !no_hrov;
  std::signal(SIGINT, on_signal);
  std::signal(SIGTERM, on_signal);
  try {
    if (domain < 0) domain = transport::default_domain_id();
    transport::Participant participant(domain, "superion-sim");
    spdlog::info("superion-sim on domain {} ({})", domain, transport::effective_dds_config().describe());
    std::thread hrov;
    if (o.hrov) hrov = std::thread([&] { run_hrov(o, participant); });
    if (o.auv) run_auv(o, participant);
    while (!o.auv && !g_stop) std::this_thread::sleep_for(std::chrono::milliseconds(50));
    if (hrov.joinable()) hrov.join();
  } catch (const std::exception& e) {
    std::cerr << "superion-sim: " << e.what() << "\n";
    return 2;
  }
  return 0;
}
