#include "wire.h"

namespace superion::transport::wire {

// --- sensor_msgs ---------------------------------------------------------------------------------
Status Traits<msg::Image>::to_wire(const msg::Image& m, C& c, Scratch&) {
  put(c.header, m.header);
  c.height = m.height;
  c.width = m.width;
  c.encoding = borrow(m.encoding);
  c.is_bigendian = m.is_bigendian;
  c.step = m.step;
  borrow_seq(c.data, m.data);
  return Status::ok();
}
void Traits<msg::Image>::from_wire(const C& c, msg::Image& m) {
  get(c.header, m.header);
  m.height = c.height;
  m.width = c.width;
  m.encoding = get_string(c.encoding);
  m.is_bigendian = c.is_bigendian;
  m.step = c.step;
  m.data.assign(c.data._buffer, c.data._buffer + c.data._length);
}

Status Traits<msg::CompressedImage>::to_wire(const msg::CompressedImage& m, C& c, Scratch&) {
  put(c.header, m.header);
  c.format = borrow(m.format);
  borrow_seq(c.data, m.data);
  return Status::ok();
}
void Traits<msg::CompressedImage>::from_wire(const C& c, msg::CompressedImage& m) {
  get(c.header, m.header);
  m.format = get_string(c.format);
  m.data.assign(c.data._buffer, c.data._buffer + c.data._length);
}

Status Traits<msg::PointCloud2>::to_wire(const msg::PointCloud2& m, C& c, Scratch& scratch) {
  put(c.header, m.header);
  c.height = m.height;
  c.width = m.width;
  scratch.fields.resize(m.fields.size());
  for (std::size_t i = 0; i < m.fields.size(); ++i) {
    auto& f = scratch.fields[i];
    f.name = borrow(m.fields[i].name);
    f.offset = m.fields[i].offset;
    f.datatype = m.fields[i].datatype;
    f.count = m.fields[i].count;
  }
  borrow_seq(c.fields, scratch.fields);
  c.is_bigendian = m.is_bigendian;
  c.point_step = m.point_step;
  c.row_step = m.row_step;
  borrow_seq(c.data, m.data);
  c.is_dense = m.is_dense;
  return Status::ok();
}
void Traits<msg::PointCloud2>::from_wire(const C& c, msg::PointCloud2& m) {
  get(c.header, m.header);
  m.height = c.height;
  m.width = c.width;
  m.fields.resize(c.fields._length);
  for (uint32_t i = 0; i < c.fields._length; ++i) {
    const auto& f = c.fields._buffer[i];
    m.fields[i] = {get_string(f.name), f.offset, f.datatype, f.count};
  }
  m.is_bigendian = c.is_bigendian;
  m.point_step = c.point_step;
  m.row_step = c.row_step;
  m.data.assign(c.data._buffer, c.data._buffer + c.data._length);
  m.is_dense = c.is_dense;
}

Status Traits<msg::Range>::to_wire(const msg::Range& m, C& c, Scratch&) {
  put(c.header, m.header);
  c.radiation_type = m.radiation_type;
  c.field_of_view = m.field_of_view;
  c.min_range = m.min_range;
  c.max_range = m.max_range;
  c.range = m.range;
  return Status::ok();
}
void Traits<msg::Range>::from_wire(const C& c, msg::Range& m) {
  get(c.header, m.header);
  m.radiation_type = c.radiation_type;
  m.field_of_view = c.field_of_view;
  m.min_range = c.min_range;
  m.max_range = c.max_range;
  m.range = c.range;
}

// --- geometry_msgs -------------------------------------------------------------------------------
Status Traits<msg::PoseStamped>::to_wire(const msg::PoseStamped& m, C& c, Scratch&) {
  put(c.header, m.header);
  put(c.pose, m.pose);
  return Status::ok();
}
void Traits<msg::PoseStamped>::from_wire(const C& c, msg::PoseStamped& m) {
  get(c.header, m.header);
  get(c.pose, m.pose);
}

Status Traits<msg::TwistStamped>::to_wire(const msg::TwistStamped& m, C& c, Scratch&) {
  put(c.header, m.header);
  put(c.twist, m.twist);
  return Status::ok();
}
void Traits<msg::TwistStamped>::from_wire(const C& c, msg::TwistStamped& m) {
  get(c.header, m.header);
  get(c.twist, m.twist);
}

// --- superion_msgs -------------------------------------------------------------------------------
Status Traits<msg::TrackState>::to_wire(const msg::TrackState& m, C& c, Scratch&) {
  put(c.header, m.header);
  c.mode = static_cast<uint8_t>(m.mode);
  put_array(c.corners, m.corners);
  put(c.box, m.box);
  c.image_width = m.image_width;
  c.image_height = m.image_height;
  c.inliers = m.inliers;
  c.matches = m.matches;
  c.phog_distance = m.phog_distance;
  c.tracker_confidence = m.tracker_confidence;
  c.processing_time_ms = m.processing_time_ms;
  return Status::ok();
}
void Traits<msg::TrackState>::from_wire(const C& c, msg::TrackState& m) {
  get(c.header, m.header);
  m.mode = static_cast<msg::TrackMode>(c.mode);
  get_array(c.corners, m.corners);
  get(c.box, m.box);
  m.image_width = c.image_width;
  m.image_height = c.image_height;
  m.inliers = c.inliers;
  m.matches = c.matches;
  m.phog_distance = c.phog_distance;
  m.tracker_confidence = c.tracker_confidence;
  m.processing_time_ms = c.processing_time_ms;
}

Status Traits<msg::IbvsState>::to_wire(const msg::IbvsState& m, C& c, Scratch&) {
  put(c.header, m.header);
  put_array(c.features, m.features);
  put_array(c.desired, m.desired);
  std::copy(m.error.begin(), m.error.end(), c.error);
  c.error_norm = m.error_norm;
  put(c.velocity, m.velocity);
  c.engaged = m.engaged;
  c.saturated_axes = m.saturated_axes;
  c.appearance_update = m.appearance_update;
  c.condition_number = m.condition_number;
  return Status::ok();
}
void Traits<msg::IbvsState>::from_wire(const C& c, msg::IbvsState& m) {
  get(c.header, m.header);
  get_array(c.features, m.features);
  get_array(c.desired, m.desired);
  std::copy(std::begin(c.error), std::end(c.error), m.error.begin());
  m.error_norm = c.error_norm;
  get(c.velocity, m.velocity);
  m.engaged = c.engaged;
  m.saturated_axes = c.saturated_axes;
  m.appearance_update = c.appearance_update;
  m.condition_number = c.condition_number;
}

Status Traits<msg::RecognitionState>::to_wire(const msg::RecognitionState& m, C& c, Scratch&) {
  put(c.header, m.header);
  c.mode = static_cast<uint8_t>(m.mode);
  if (auto s = put_bounded(c.model_id, m.model_id, "model_id"); !s) return s;
  c.fitness_m = m.fitness_m;
  put(c.pose, m.pose);
  c.pose_seq = m.pose_seq;
  c.consecutive_failures = m.consecutive_failures;
  c.grasp_confirmed = m.grasp_confirmed;
  return Status::ok();
}
void Traits<msg::RecognitionState>::from_wire(const C& c, msg::RecognitionState& m) {
  get(c.header, m.header);
  m.mode = static_cast<msg::RecognitionMode>(c.mode);
  m.model_id = get_bounded(c.model_id);
  m.fitness_m = c.fitness_m;
  get(c.pose, m.pose);
  m.pose_seq = c.pose_seq;
  m.consecutive_failures = c.consecutive_failures;
  m.grasp_confirmed = c.grasp_confirmed;
}

Status Traits<msg::OperatorCommand>::to_wire(const msg::OperatorCommand& m, C& c, Scratch&) {
  put(c.header, m.header);
  c.command_id = m.command_id;
  if (auto s = put_bounded(c.issuer, m.issuer, "issuer"); !s) return s;
  if (auto s = put_bounded(c.target_role, m.target_role, "target_role"); !s) return s;
  c.kind = static_cast<uint8_t>(m.kind);
  put(c.roi, m.roi);
  put(c.roi_frame_stamp, m.roi_frame_stamp);
  if (auto s = put_bounded(c.model_id, m.model_id, "model_id"); !s) return s;
  c.pose_seq = m.pose_seq;
  return Status::ok();
}
void Traits<msg::OperatorCommand>::from_wire(const C& c, msg::OperatorCommand& m) {
  get(c.header, m.header);
  m.command_id = c.command_id;
  m.issuer = get_bounded(c.issuer);
  m.target_role = get_bounded(c.target_role);
  m.kind = static_cast<msg::CommandKind>(c.kind);
  get(c.roi, m.roi);
  get(c.roi_frame_stamp, m.roi_frame_stamp);
  m.model_id = get_bounded(c.model_id);
  m.pose_seq = c.pose_seq;
}

Status Traits<msg::CommandAck>::to_wire(const msg::CommandAck& m, C& c, Scratch&) {
  put(c.header, m.header);
  c.command_id = m.command_id;
  if (auto s = put_bounded(c.issuer, m.issuer, "issuer"); !s) return s;
  if (auto s = put_bounded(c.responder, m.responder, "responder"); !s) return s;
  c.accepted = m.accepted;
  return put_bounded(c.reason, m.reason, "reason");
}
void Traits<msg::CommandAck>::from_wire(const C& c, msg::CommandAck& m) {
  get(c.header, m.header);
  m.command_id = c.command_id;
  m.issuer = get_bounded(c.issuer);
  m.responder = get_bounded(c.responder);
  m.accepted = c.accepted;
  m.reason = get_bounded(c.reason);
}

Status Traits<msg::VehicleNavigation>::to_wire(const msg::VehicleNavigation& m, C& c, Scratch&) {
  put(c.header, m.header);
  if (auto s = put_bounded(c.vehicle, m.vehicle, "vehicle"); !s) return s;
  put(c.pose, m.pose);
  c.altitude_m = m.altitude_m;
  put(c.velocity, m.velocity);
  return Status::ok();
}
void Traits<msg::VehicleNavigation>::from_wire(const C& c, msg::VehicleNavigation& m) {
  get(c.header, m.header);
  m.vehicle = get_bounded(c.vehicle);
  get(c.pose, m.pose);
  m.altitude_m = c.altitude_m;
  get(c.velocity, m.velocity);
}

Status Traits<msg::Heartbeat>::to_wire(const msg::Heartbeat& m, C& c, Scratch& scratch) {
  put(c.header, m.header);
  if (auto s = put_bounded(c.process, m.process, "process"); !s) return s;
  if (auto s = put_bounded(c.role, m.role, "role"); !s) return s;
  c.seq = m.seq;
  c.uptime_s = m.uptime_s;
  if (m.pipelines.size() > msg::kMaxPipelines) {
    return Status::error("pipelines: " + std::to_string(m.pipelines.size()) + " entries, at most " +
                         std::to_string(msg::kMaxPipelines));
  }
  scratch.pipelines.resize(m.pipelines.size());
  for (std::size_t i = 0; i < m.pipelines.size(); ++i) {
    if (auto s = put_bounded(scratch.pipelines[i].name, m.pipelines[i].name, "pipelines.name"); !s) {
      return s;
    }
    scratch.pipelines[i].rate_hz = m.pipelines[i].rate_hz;
  }
  borrow_seq(c.pipelines, scratch.pipelines);
  return put_bounded(c.last_error, m.last_error, "last_error");
}
void Traits<msg::Heartbeat>::from_wire(const C& c, msg::Heartbeat& m) {
  get(c.header, m.header);
  m.process = get_bounded(c.process);
  m.role = get_bounded(c.role);
  m.seq = c.seq;
  m.uptime_s = c.uptime_s;
  m.pipelines.resize(c.pipelines._length);
  for (uint32_t i = 0; i < c.pipelines._length; ++i) {
    m.pipelines[i] = {get_bounded(c.pipelines._buffer[i].name), c.pipelines._buffer[i].rate_hz};
  }
  m.last_error = get_bounded(c.last_error);
}

Status Traits<msg::BodyVelocityReq>::to_wire(const msg::BodyVelocityReq& m, C& c, Scratch&) {
  put(c.header, m.header);
  if (auto s = put_bounded(c.goal.requester, m.goal.requester, "goal.requester"); !s) return s;
  c.goal.priority = m.goal.priority;
  put(c.twist, m.twist);
  const auto& d = m.disable_axis;
  c.disable_axis = {d.x, d.y, d.z, d.roll, d.pitch, d.yaw};
  return Status::ok();
}
void Traits<msg::BodyVelocityReq>::from_wire(const C& c, msg::BodyVelocityReq& m) {
  get(c.header, m.header);
  m.goal.requester = get_bounded(c.goal.requester);
  m.goal.priority = c.goal.priority;
  get(c.twist, m.twist);
  const auto& d = c.disable_axis;
  m.disable_axis = {d.x, d.y, d.z, d.roll, d.pitch, d.yaw};
}

}  // namespace superion::transport::wire
