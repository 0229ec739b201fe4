#pragma once
// Private: the velocity command in the form the vehicle takes: geometry_msgs/TwistStamped
// (`vehicle_interface: twist`) or a COLA2 body velocity request (`cola2`: requester, priority,
// the axes left to the vehicle). Stamped with the publication time: the vehicle refuses a stale
// one. Not thread-safe: the AUV pipeline calls it under its velocity lock.
#include <memory>

#include "engine_context.h"
#include "superion/servo/ibvs_state.h"

namespace superion::runtime {

class VehicleOutput {
 public:
  VehicleOutput(transport::Participant& participant, const AuvConfig& cfg);
  Status publish(const servo::Twist& v, std::int64_t stamp_ns);

 private:
  const AuvConfig& cfg_;
  std::unique_ptr<transport::Writer<msg::TwistStamped>> twist_;
  std::unique_ptr<transport::Writer<msg::BodyVelocityReq>> cola2_;
};

// The body velocity request of a twist (exposed for tests through the engine's behaviour only).
msg::BodyVelocityReq to_body_velocity_req(const servo::Twist& v, std::int64_t stamp_ns, const VehicleInterfaceConfig& c);

}  // namespace superion::runtime
