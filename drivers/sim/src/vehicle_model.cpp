#include "superion/sim/vehicle_model.h"

#include <cmath>
#include <stdexcept>
#include <string>

namespace superion::sim {
namespace {
const Twist6 kZero = Twist6::Zero();
}

void VehicleModelConfig::validate() const {
  if (!time_constant_s.allFinite() || time_constant_s.minCoeff() <= 0.01) {
    throw std::invalid_argument("sim.vehicle.time_constant_s: every entry must be > 0.01 s");
  }
  if (!current_world_m_s.allFinite() || current_world_m_s.norm() > 3) {
    throw std::invalid_argument("sim.vehicle.current_m_s: must be finite and below 3 m/s");
  }
  if (!std::isfinite(yaw_disturbance_rad_s) || std::abs(yaw_disturbance_rad_s) > 0.5) {
    throw std::invalid_argument("sim.vehicle.yaw_disturbance_rad_s: must be finite and within +-0.5 rad/s");
  }
  if (!(command_timeout_s > 0 && command_timeout_s <= 10)) {
    throw std::invalid_argument("sim.vehicle.command_timeout_s: must be in (0, 10] s");
  }
  if (!max_velocity.allFinite() || max_velocity.minCoeff() <= 0) {
    throw std::invalid_argument("sim.vehicle.max_velocity: every entry must be positive");
  }
}

VehicleModel::VehicleModel(const VehicleModelConfig& config, const Eigen::Isometry3d& T_world_robot)
    : config_(config), T_world_robot_(T_world_robot) {
  config_.validate();
}

void VehicleModel::command(const Twist6& body_velocity, double stamp_s) {
  if (!body_velocity.allFinite()) return;  // never act on a non-finite command
  command_ = body_velocity.cwiseMax(-config_.max_velocity).cwiseMin(config_.max_velocity);
  command_stamp_s_ = stamp_s;
}

bool VehicleModel::command_is_stale(double now_s) const { return now_s - command_stamp_s_ > config_.command_timeout_s; }

const Twist6& VehicleModel::active_command(double now_s) const { return command_is_stale(now_s) ? kZero : command_; }

void VehicleModel::step(double dt_s, double now_s) {
  const Twist6& target = active_command(now_s);
  for (int i = 0; i < 6; ++i) {
    // Exact discretisation of dv/dt = (v* - v) / tau.
    velocity_[i] += (target[i] - velocity_[i]) * (1.0 - std::exp(-dt_s / config_.time_constant_s[i]));
  }
  const Eigen::Matrix3d R = T_world_robot_.linear();
  T_world_robot_.translation() += (R * velocity_.head<3>() + config_.current_world_m_s) * dt_s;
  const Eigen::Vector3d omega = velocity_.tail<3>() * dt_s;  // body rates
  if (omega.norm() > 0) T_world_robot_.linear() = R * Eigen::AngleAxisd(omega.norm(), omega.normalized()).toRotationMatrix();
  // The disturbance turns the vehicle about the world's vertical (NED: down, so positive is to starboard).
  if (config_.yaw_disturbance_rad_s != 0.0) {
    T_world_robot_.linear() =
        Eigen::AngleAxisd(config_.yaw_disturbance_rad_s * dt_s, Eigen::Vector3d::UnitZ()).toRotationMatrix() *
        T_world_robot_.linear();
  }
  // Held level: remove roll and pitch that were not commanded (a passively stable vehicle).
  if (std::abs(target[3]) < 1e-9 && std::abs(target[4]) < 1e-9) {
    const Eigen::Vector3d x = T_world_robot_.linear().col(0);
    const double yaw = std::atan2(x.y(), x.x());
    T_world_robot_.linear() = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  }
}

}  // namespace superion::sim
