#include "vehicle_output.h"

namespace superion::runtime {

msg::BodyVelocityReq to_body_velocity_req(const servo::Twist& v, std::int64_t stamp_ns, const VehicleInterfaceConfig& c) {
  msg::BodyVelocityReq r;
  r.header = {transport::to_time_msg(stamp_ns), "base_link"};
  r.goal.requester = c.requester;
  r.goal.priority = c.priority;
  const auto& d = c.disable_axis;
  r.disable_axis = {d[0], d[1], d[2], d[3], d[4], d[5]};
  // A disabled axis is left to the vehicle: its value is zero, never a stale IBVS output.
  r.twist.linear = {d[0] ? 0.0 : v[0], d[1] ? 0.0 : v[1], d[2] ? 0.0 : v[2]};
  r.twist.angular = {d[3] ? 0.0 : v[3], d[4] ? 0.0 : v[4], d[5] ? 0.0 : v[5]};
  return r;
}

VehicleOutput::VehicleOutput(transport::Participant& participant, const AuvConfig& cfg) : cfg_(cfg) {
  if (cfg.vehicle_interface.kind == "cola2") {
    cola2_ = std::make_unique<transport::Writer<msg::BodyVelocityReq>>(participant, cfg.velocity_topic, transport::Qos::sensor(1));
  } else {
    twist_ = std::make_unique<transport::Writer<msg::TwistStamped>>(participant, cfg.velocity_topic, transport::Qos::sensor(1));
  }
}

Status VehicleOutput::publish(const servo::Twist& v, std::int64_t stamp_ns) {
  if (cola2_) return cola2_->write(to_body_velocity_req(v, stamp_ns, cfg_.vehicle_interface));
  msg::TwistStamped t;
  t.header = {transport::to_time_msg(stamp_ns), "base_link"};
  t.twist.linear = {v[0], v[1], v[2]};
  t.twist.angular = {v[3], v[4], v[5]};
  return twist_->write(t);
}

}  // namespace superion::runtime
