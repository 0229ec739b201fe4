#include "superion/transport/validation.h"

#include <cmath>

namespace superion::transport {
namespace {

std::string to_s(std::uint64_t v) { return std::to_string(v); }

bool finite(float v) { return std::isfinite(v); }
bool finite(const msg::Pose& p) {
  return std::isfinite(p.position.x) && std::isfinite(p.position.y) &&
         std::isfinite(p.position.z) && std::isfinite(p.orientation.x) &&
         std::isfinite(p.orientation.y) && std::isfinite(p.orientation.z) &&
         std::isfinite(p.orientation.w);
}
bool finite(const msg::Vector3& v) {
  return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}
bool finite(const msg::Twist& t) { return finite(t.linear) && finite(t.angular); }

Status check_stamp(const msg::Header& h) {
  if (h.stamp.nanosec >= 1'000'000'000U) {
    return Status::error("header.stamp.nanosec " + to_s(h.stamp.nanosec) + " is not below 1e9");
  }
  return Status::ok();
}

}  // namespace

int bytes_per_pixel(const std::string& encoding) {
  if (encoding == "mono8" || encoding == "8UC1") return 1;
  if (encoding == "bgr8" || encoding == "rgb8" || encoding == "8UC3") return 3;
  if (encoding == "bgra8" || encoding == "rgba8" || encoding == "8UC4") return 4;
  if (encoding == "mono16" || encoding == "16UC1") return 2;
  if (encoding == "32FC1") return 4;
  return 0;
}

int datatype_size(std::uint8_t datatype) {
  switch (datatype) {
    case msg::PointField::kInt8:
    case msg::PointField::kUint8: return 1;
    case msg::PointField::kInt16:
    case msg::PointField::kUint16: return 2;
    case msg::PointField::kInt32:
    case msg::PointField::kUint32:
    case msg::PointField::kFloat32: return 4;
    case msg::PointField::kFloat64: return 8;
    default: return 0;
  }
}

Status validate(const msg::Image& image) {
  if (Status s = check_stamp(image.header); !s) return s;
  const int bpp = bytes_per_pixel(image.encoding);
  if (bpp == 0) return Status::error("image: unknown encoding '" + image.encoding + "'");
  if (image.is_bigendian > 1) {
    return Status::error("image: is_bigendian is " + to_s(image.is_bigendian) + ", not 0 or 1");
  }
  if (image.width > kMaxImageSide || image.height > kMaxImageSide) {
    return Status::error("image: " + to_s(image.width) + "x" + to_s(image.height) +
                         " exceeds the " + to_s(kMaxImageSide) + " pixel side limit");
  }
  const std::uint64_t min_step = std::uint64_t{image.width} * static_cast<std::uint64_t>(bpp);
  if (image.step < min_step) {
    return Status::error("image: step " + to_s(image.step) + " is less than width " +
                         to_s(image.width) + " x " + std::to_string(bpp) + " bytes (" +
                         image.encoding + ")");
  }
  const std::uint64_t expected = std::uint64_t{image.step} * image.height;
  if (expected > kMaxImageBytes) {
    return Status::error("image: " + to_s(expected) + " bytes exceeds the limit of " +
                         to_s(kMaxImageBytes));
  }
  if (image.data.size() != expected) {
    return Status::error("image: data has " + to_s(image.data.size()) + " bytes, step " +
                         to_s(image.step) + " x height " + to_s(image.height) + " needs " +
                         to_s(expected));
  }
  return Status::ok();
}

Status validate(const msg::CompressedImage& image) {
  if (Status s = check_stamp(image.header); !s) return s;
  if (image.data.empty()) return Status::error("compressed image: no data");
  if (image.data.size() > kMaxImageBytes) {
    return Status::error("compressed image: " + to_s(image.data.size()) + " bytes exceeds the limit");
  }
  const bool jpeg = image.format.find("jpeg") != std::string::npos ||
                    image.format.find("jpg") != std::string::npos;
  const bool png = image.format.find("png") != std::string::npos;
  if (!jpeg && !png) {
    return Status::error("compressed image: unsupported format '" + image.format + "'");
  }
  return Status::ok();
}

Status validate(const msg::PointCloud2& cloud) {
  if (Status s = check_stamp(cloud.header); !s) return s;
  if (cloud.fields.empty() && cloud.width * std::uint64_t{cloud.height} != 0) {
    return Status::error("cloud: no fields");
  }
  for (const msg::PointField& f : cloud.fields) {
    const int size = datatype_size(f.datatype);
    if (size == 0) {
      return Status::error("cloud: field '" + f.name + "' has unknown datatype " +
                           to_s(f.datatype));
    }
    if (f.count == 0) return Status::error("cloud: field '" + f.name + "' has count 0");
    const std::uint64_t end = std::uint64_t{f.offset} + std::uint64_t{f.count} * size;
    if (end > cloud.point_step) {
      return Status::error("cloud: field '" + f.name + "' ends at byte " + to_s(end) +
                           ", past the point step " + to_s(cloud.point_step));
    }
  }
  const std::uint64_t min_row = std::uint64_t{cloud.width} * cloud.point_step;
  if (cloud.row_step < min_row) {
    return Status::error("cloud: row_step " + to_s(cloud.row_step) + " is less than width " +
                         to_s(cloud.width) + " x point_step " + to_s(cloud.point_step));
  }
  const std::uint64_t expected = std::uint64_t{cloud.row_step} * cloud.height;
  if (expected > kMaxCloudBytes) {
    return Status::error("cloud: " + to_s(expected) + " bytes exceeds the limit of " +
                         to_s(kMaxCloudBytes));
  }
  if (cloud.data.size() != expected) {
    return Status::error("cloud: data has " + to_s(cloud.data.size()) + " bytes, row_step " +
                         to_s(cloud.row_step) + " x height " + to_s(cloud.height) + " needs " +
                         to_s(expected));
  }
  return Status::ok();
}

Status validate(const msg::Range& range) {
  if (Status s = check_stamp(range.header); !s) return s;
  if (range.radiation_type > msg::Range::kInfrared) {
    return Status::error("range: radiation_type " + to_s(range.radiation_type) + " is unknown");
  }
  return Status::ok();
}

Status validate(const msg::TrackState& state) {
  if (Status s = check_stamp(state.header); !s) return s;
  if (static_cast<int>(state.mode) > static_cast<int>(msg::TrackMode::hold)) {
    return Status::error("track state: mode " + to_s(static_cast<int>(state.mode)) + " is unknown");
  }
  if (state.mode != msg::TrackMode::lost) {
    for (const auto& c : state.corners) {
      if (!finite(c.x) || !finite(c.y)) return Status::error("track state: a corner is not finite");
    }
  }
  return Status::ok();
}

Status validate(const msg::IbvsState& state) {
  if (Status s = check_stamp(state.header); !s) return s;
  if (!finite(state.velocity)) return Status::error("IBVS state: velocity is not finite");
  if (state.saturated_axes > 63) return Status::error("IBVS state: saturated_axes has unknown bits");
  return Status::ok();
}

Status validate(const msg::RecognitionState& state) {
  if (Status s = check_stamp(state.header); !s) return s;
  if (static_cast<int>(state.mode) > static_cast<int>(msg::RecognitionMode::tracking)) {
    return Status::error("recognition state: mode " + to_s(static_cast<int>(state.mode)) +
                         " is unknown");
  }
  if (state.mode != msg::RecognitionMode::not_detected && !finite(state.pose)) {
    return Status::error("recognition state: pose is not finite");
  }
  return Status::ok();
}

Status validate(const msg::OperatorCommand& command) {
  if (Status s = check_stamp(command.header); !s) return s;
  if (static_cast<int>(command.kind) > static_cast<int>(msg::CommandKind::reject_grasp)) {
    return Status::error("operator command " + to_s(command.command_id) + ": kind " +
                         to_s(static_cast<int>(command.kind)) + " is unknown");
  }
  if (command.issuer.empty()) {
    return Status::error("operator command " + to_s(command.command_id) + ": no issuer");
  }
  if (command.kind == msg::CommandKind::select_roi) {
    const auto& r = command.roi;
    if (!finite(r.x) || !finite(r.y) || !finite(r.width) || !finite(r.height) || r.width <= 0 ||
        r.height <= 0 || r.x < 0 || r.y < 0) {
      return Status::error("operator command " + to_s(command.command_id) +
                           ": ROI must be finite, at x, y >= 0, with positive size");
    }
  }
  if (command.kind == msg::CommandKind::select_model && command.model_id.empty()) {
    return Status::error("operator command " + to_s(command.command_id) + ": no model_id");
  }
  return Status::ok();
}

Status validate(const msg::CommandAck& ack) { return check_stamp(ack.header); }

Status validate(const msg::VehicleNavigation& nav) {
  if (Status s = check_stamp(nav.header); !s) return s;
  if (!finite(nav.pose)) return Status::error("navigation: pose is not finite");
  return Status::ok();
}

Status validate(const msg::Heartbeat& heartbeat) { return check_stamp(heartbeat.header); }

Status validate(const msg::PoseStamped& pose) {
  if (Status s = check_stamp(pose.header); !s) return s;
  if (!finite(pose.pose)) return Status::error("pose: not finite");
  return Status::ok();
}

Status validate(const msg::TwistStamped& twist) {
  if (Status s = check_stamp(twist.header); !s) return s;
  if (!finite(twist.twist)) return Status::error("twist: not finite");
  return Status::ok();
}

Status validate(const msg::BodyVelocityReq& request) {
  if (Status s = check_stamp(request.header); !s) return s;
  if (request.goal.requester.empty()) return Status::error("body velocity request: no goal.requester");
  if (!finite(request.twist)) return Status::error("body velocity request: twist is not finite");
  return Status::ok();
}

}  // namespace superion::transport
