#include "yaml_print.h"

#include <fmt/format.h>

namespace superion::bus {
namespace {

// Double-quoted YAML scalar.
std::string q(const std::string& s) {
  std::string out = "\"";
  for (const char c : s) {
    if (c == '"' || c == '\\') {
      out += '\\';
      out += c;
    } else if (static_cast<unsigned char>(c) < 0x20) {
      out += fmt::format("\\x{:02x}", static_cast<unsigned char>(c));
    } else {
      out += c;
    }
  }
  return out + "\"";
}

std::string header(const msg::Header& h) {
  return fmt::format("header:\n  stamp: {{sec: {}, nanosec: {}}}\n  frame_id: {}\n", h.stamp.sec,
                     h.stamp.nanosec, q(h.frame_id));
}
std::string vec(const msg::Vector3& v) { return fmt::format("{{x: {}, y: {}, z: {}}}", v.x, v.y, v.z); }
std::string pose(const msg::Pose& p, const char* indent) {
  return fmt::format("{0}position: {{x: {1}, y: {2}, z: {3}}}\n{0}orientation: {{x: {4}, y: {5}, z: {6}, w: {7}}}\n",
                     indent, p.position.x, p.position.y, p.position.z, p.orientation.x,
                     p.orientation.y, p.orientation.z, p.orientation.w);
}
std::string twist(const msg::Twist& t, const char* indent) {
  return fmt::format("{0}linear: {1}\n{0}angular: {2}\n", indent, vec(t.linear), vec(t.angular));
}
template <std::size_t N>
std::string points(const std::array<msg::ImagePoint, N>& pts) {
  std::string out = "[";
  for (std::size_t i = 0; i < N; ++i) {
    out += fmt::format("{}{{x: {}, y: {}}}", i == 0 ? "" : ", ", pts[i].x, pts[i].y);
  }
  return out + "]";
}
std::string box(const msg::ImageBox& b) {
  return fmt::format("{{x: {}, y: {}, width: {}, height: {}}}", b.x, b.y, b.width, b.height);
}
std::string bytes(std::size_t n) { return fmt::format("<{} bytes>", n); }

const char* name(msg::TrackMode m) {
  switch (m) {
    case msg::TrackMode::detect: return "DETECT";
    case msg::TrackMode::track: return "TRACK";
    case msg::TrackMode::lost: return "LOST";
    case msg::TrackMode::hold: return "HOLD";
  }
  return "?";
}
const char* name(msg::RecognitionMode m) {
  switch (m) {
    case msg::RecognitionMode::not_detected: return "NOT_DETECTED";
    case msg::RecognitionMode::detected: return "DETECTED";
    case msg::RecognitionMode::tracking: return "TRACKING";
  }
  return "?";
}
const char* name(msg::CommandKind k) {
  switch (k) {
    case msg::CommandKind::select_roi: return "SELECT_ROI";
    case msg::CommandKind::engage_servo: return "ENGAGE_SERVO";
    case msg::CommandKind::disengage_servo: return "DISENGAGE_SERVO";
    case msg::CommandKind::estop: return "ESTOP";
    case msg::CommandKind::reset: return "RESET";
    case msg::CommandKind::select_model: return "SELECT_MODEL";
    case msg::CommandKind::confirm_grasp: return "CONFIRM_GRASP";
    case msg::CommandKind::reject_grasp: return "REJECT_GRASP";
  }
  return "?";
}

}  // namespace

std::string to_yaml(const msg::Image& m) {
  return header(m.header) + fmt::format("height: {}\nwidth: {}\nencoding: {}\nis_bigendian: {}\nstep: {}\ndata: {}\n",
                                        m.height, m.width, q(m.encoding), m.is_bigendian, m.step,
                                        bytes(m.data.size()));
}
std::string to_yaml(const msg::CompressedImage& m) {
  return header(m.header) + fmt::format("format: {}\ndata: {}\n", q(m.format), bytes(m.data.size()));
}
std::string to_yaml(const msg::PointCloud2& m) {
  std::string out = header(m.header) + fmt::format("height: {}\nwidth: {}\nfields:\n", m.height, m.width);
  for (const auto& f : m.fields) {
    out += fmt::format("  - {{name: {}, offset: {}, datatype: {}, count: {}}}\n", q(f.name), f.offset,
                       f.datatype, f.count);
  }
  return out + fmt::format("is_bigendian: {}\npoint_step: {}\nrow_step: {}\ndata: {}\nis_dense: {}\n",
                           m.is_bigendian, m.point_step, m.row_step, bytes(m.data.size()), m.is_dense);
}
std::string to_yaml(const msg::Range& m) {
  return header(m.header) + fmt::format("radiation_type: {}\nfield_of_view: {}\nmin_range: {}\nmax_range: {}\nrange: {}\n",
                                        m.radiation_type, m.field_of_view, m.min_range, m.max_range, m.range);
}
std::string to_yaml(const msg::PoseStamped& m) { return header(m.header) + "pose:\n" + pose(m.pose, "  "); }
std::string to_yaml(const msg::TwistStamped& m) {
  return header(m.header) + "twist:\n" + twist(m.twist, "  ");
}
std::string to_yaml(const msg::TrackState& m) {
  return header(m.header) +
         fmt::format("mode: {}\ncorners: {}\nbox: {}\nimage_width: {}\nimage_height: {}\ninliers: {}\nmatches: {}\n"
                     "phog_distance: {}\ntracker_confidence: {}\nprocessing_time_ms: {}\n",
                     name(m.mode), points(m.corners), box(m.box), m.image_width, m.image_height,
                     m.inliers, m.matches, m.phog_distance, m.tracker_confidence, m.processing_time_ms);
}
std::string to_yaml(const msg::IbvsState& m) {
  return header(m.header) +
         fmt::format("features: {}\ndesired: {}\nerror: [{}]\nerror_norm: {}\nvelocity:\n{}engaged: {}\n"
                     "saturated_axes: {}\nappearance_update: {}\ncondition_number: {}\n",
                     points(m.features), points(m.desired), fmt::join(m.error, ", "), m.error_norm,
                     twist(m.velocity, "  "), m.engaged, m.saturated_axes, m.appearance_update,
                     m.condition_number);
}
std::string to_yaml(const msg::RecognitionState& m) {
  return header(m.header) +
         fmt::format("mode: {}\nmodel_id: {}\nfitness_m: {}\npose:\n{}pose_seq: {}\nconsecutive_failures: {}\ngrasp_confirmed: {}\n",
                     name(m.mode), q(m.model_id), m.fitness_m, pose(m.pose, "  "), m.pose_seq,
                     m.consecutive_failures, m.grasp_confirmed);
}
std::string to_yaml(const msg::OperatorCommand& m) {
  return header(m.header) +
         fmt::format("command_id: {}\nissuer: {}\ntarget_role: {}\nkind: {}\nroi: {}\nroi_frame_stamp: {{sec: {}, nanosec: {}}}\n"
                     "model_id: {}\npose_seq: {}\n",
                     m.command_id, q(m.issuer), q(m.target_role), name(m.kind), box(m.roi),
                     m.roi_frame_stamp.sec, m.roi_frame_stamp.nanosec, q(m.model_id), m.pose_seq);
}
std::string to_yaml(const msg::CommandAck& m) {
  return header(m.header) + fmt::format("command_id: {}\nissuer: {}\nresponder: {}\naccepted: {}\nreason: {}\n",
                                        m.command_id, q(m.issuer), q(m.responder), m.accepted, q(m.reason));
}
std::string to_yaml(const msg::VehicleNavigation& m) {
  return header(m.header) + fmt::format("vehicle: {}\npose:\n{}altitude_m: {}\nvelocity:\n{}", q(m.vehicle),
                                        pose(m.pose, "  "), m.altitude_m, twist(m.velocity, "  "));
}
std::string to_yaml(const msg::Heartbeat& m) {
  std::string out = header(m.header) + fmt::format("process: {}\nrole: {}\nseq: {}\nuptime_s: {}\npipelines:\n",
                                                   q(m.process), q(m.role), m.seq, m.uptime_s);
  for (const auto& p : m.pipelines) out += fmt::format("  - {{name: {}, rate_hz: {}}}\n", q(p.name), p.rate_hz);
  return out + fmt::format("last_error: {}\n", q(m.last_error));
}

}  // namespace superion::bus
