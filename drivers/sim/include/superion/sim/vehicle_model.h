#pragma once
// A vehicle whose body velocity follows the commanded one with a first-order lag per degree of
// freedom, drifting with a constant ocean current and turned by a constant yaw disturbance (a
// tether's pull, an uneven current on the hull); roll and pitch are held level unless
// commanded. Like a real vehicle controller it refuses a command older than command_timeout_s
// (and stops when commands stop coming): the safety net when the engine dies.
#include <Eigen/Geometry>

namespace superion::sim {

using Twist6 = Eigen::Matrix<double, 6, 1>;  // surge, sway, heave (m/s), roll, pitch, yaw rates (rad/s)

struct VehicleModelConfig {
  Twist6 time_constant_s = (Twist6() << 1.0, 1.2, 0.8, 0.5, 0.5, 0.8).finished();
  Eigen::Vector3d current_world_m_s = Eigen::Vector3d::Zero();  // NED
  double yaw_disturbance_rad_s = 0.0;  // added to the yaw rate, positive to starboard; |.| <= 0.5
  double command_timeout_s = 0.5;
  Twist6 max_velocity = (Twist6() << 1.0, 0.6, 0.6, 0.3, 0.3, 0.6).finished();
  void validate() const;
};

class VehicleModel {
 public:
  VehicleModel(const VehicleModelConfig& config, const Eigen::Isometry3d& T_world_robot);

  // A velocity command in the robot frame, stamped by its sender (seconds, same clock as now_s).
  void command(const Twist6& body_velocity, double stamp_s);
  // Advances the state by dt. A command older than the timeout counts as zero.
  void step(double dt_s, double now_s);

  [[nodiscard]] const Eigen::Isometry3d& T_world_robot() const { return T_world_robot_; }
  [[nodiscard]] const Twist6& velocity() const { return velocity_; }  // body, relative to the water
  [[nodiscard]] bool command_is_stale(double now_s) const;
  [[nodiscard]] const Twist6& active_command(double now_s) const;

 private:
  VehicleModelConfig config_;
  Eigen::Isometry3d T_world_robot_;
  Twist6 velocity_ = Twist6::Zero();
  Twist6 command_ = Twist6::Zero();
  double command_stamp_s_ = -1e18;
};

}  // namespace superion::sim
