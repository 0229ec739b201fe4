#pragma once
// Private to engine/transport: the mapping between the C++ messages (messages.h) and the C types
// that idlc generates. Writing borrows the C++ buffers (no payload copy before serialization);
// reading copies out of the loaned sample.

#include <dds/dds.h>

#include <cstring>
#include <string>
#include <vector>

#include "builtin_interfaces.h"
#include "geometry_msgs.h"
#include "sensor_msgs.h"
#include "std_msgs.h"
#include "superion/common/result.h"
#include "superion/transport/messages.h"
#include "superion_msgs.h"

namespace superion::transport::wire {

// Storage that a C sample being written points into, kept alive until dds_write returns.
struct Scratch {
  std::vector<sensor_msgs_msg_dds__PointField_> fields;
  std::vector<superion_msgs_msg_dds__PipelineRate_> pipelines;
};

// --- helpers -------------------------------------------------------------------------------------
inline char* borrow(const std::string& s) { return const_cast<char*>(s.c_str()); }

template <class Seq, class Elem>
void borrow_seq(Seq& seq, const std::vector<Elem>& v) {
  seq._buffer = const_cast<Elem*>(v.data());
  seq._length = seq._maximum = static_cast<uint32_t>(v.size());
  seq._release = false;
}

template <std::size_t N>
Status put_bounded(char (&dst)[N], const std::string& src, const char* field) {
  if (src.size() > N - 1) {
    return Status::error(std::string{field} + ": " + std::to_string(src.size()) +
                         " characters, at most " + std::to_string(N - 1));
  }
  std::memcpy(dst, src.c_str(), src.size() + 1);
  return Status::ok();
}

template <std::size_t N>
std::string get_bounded(const char (&src)[N]) {
  return std::string{src, strnlen(src, N)};
}

inline std::string get_string(const char* s) { return s != nullptr ? std::string{s} : std::string{}; }

inline void put(builtin_interfaces_msg_dds__Time_& c, const msg::Time& m) {
  c.sec = m.sec;
  c.nanosec = m.nanosec;
}
inline void get(const builtin_interfaces_msg_dds__Time_& c, msg::Time& m) {
  m.sec = c.sec;
  m.nanosec = c.nanosec;
}
inline void put(std_msgs_msg_dds__Header_& c, const msg::Header& m) {
  put(c.stamp, m.stamp);
  c.frame_id = borrow(m.frame_id);
}
inline void get(const std_msgs_msg_dds__Header_& c, msg::Header& m) {
  get(c.stamp, m.stamp);
  m.frame_id = get_string(c.frame_id);
}
inline void put(geometry_msgs_msg_dds__Vector3_& c, const msg::Vector3& m) {
  c.x = m.x, c.y = m.y, c.z = m.z;
}
inline void get(const geometry_msgs_msg_dds__Vector3_& c, msg::Vector3& m) {
  m.x = c.x, m.y = c.y, m.z = c.z;
}
inline void put(geometry_msgs_msg_dds__Pose_& c, const msg::Pose& m) {
  c.position.x = m.position.x, c.position.y = m.position.y, c.position.z = m.position.z;
  c.orientation.x = m.orientation.x, c.orientation.y = m.orientation.y;
  c.orientation.z = m.orientation.z, c.orientation.w = m.orientation.w;
}
inline void get(const geometry_msgs_msg_dds__Pose_& c, msg::Pose& m) {
  m.position.x = c.position.x, m.position.y = c.position.y, m.position.z = c.position.z;
  m.orientation.x = c.orientation.x, m.orientation.y = c.orientation.y;
  m.orientation.z = c.orientation.z, m.orientation.w = c.orientation.w;
}
inline void put(geometry_msgs_msg_dds__Twist_& c, const msg::Twist& m) {
  put(c.linear, m.linear);
  put(c.angular, m.angular);
}
inline void get(const geometry_msgs_msg_dds__Twist_& c, msg::Twist& m) {
  get(c.linear, m.linear);
  get(c.angular, m.angular);
}
inline void put(superion_msgs_msg_dds__ImagePoint_& c, const msg::ImagePoint& m) {
  c.x = m.x, c.y = m.y;
}
inline void get(const superion_msgs_msg_dds__ImagePoint_& c, msg::ImagePoint& m) {
  m.x = c.x, m.y = c.y;
}
inline void put(superion_msgs_msg_dds__ImageBox_& c, const msg::ImageBox& m) {
  c.x = m.x, c.y = m.y, c.width = m.width, c.height = m.height;
}
inline void get(const superion_msgs_msg_dds__ImageBox_& c, msg::ImageBox& m) {
  m.x = c.x, m.y = c.y, m.width = c.width, m.height = c.height;
}
template <class C, class M, std::size_t N>
void put_array(C (&c)[N], const std::array<M, N>& m) {
  for (std::size_t i = 0; i < N; ++i) put(c[i], m[i]);
}
template <class C, class M, std::size_t N>
void get_array(const C (&c)[N], std::array<M, N>& m) {
  for (std::size_t i = 0; i < N; ++i) get(c[i], m[i]);
}

// --- per-type traits -----------------------------------------------------------------------------
template <class T>
struct Traits;

#define SUPERION_WIRE_TYPE(CPP, CTYPE)                                             \
  template <>                                                                      \
  struct Traits<CPP> {                                                             \
    using C = CTYPE;                                                               \
    static const dds_topic_descriptor_t* descriptor() { return &CTYPE##_desc; }    \
    static Status to_wire(const CPP& m, C& c, Scratch& scratch);                   \
    static void from_wire(const C& c, CPP& m);                                     \
  };

SUPERION_WIRE_TYPE(msg::Image, sensor_msgs_msg_dds__Image_)
SUPERION_WIRE_TYPE(msg::CompressedImage, sensor_msgs_msg_dds__CompressedImage_)
SUPERION_WIRE_TYPE(msg::PointCloud2, sensor_msgs_msg_dds__PointCloud2_)
SUPERION_WIRE_TYPE(msg::Range, sensor_msgs_msg_dds__Range_)
SUPERION_WIRE_TYPE(msg::PoseStamped, geometry_msgs_msg_dds__PoseStamped_)
SUPERION_WIRE_TYPE(msg::TwistStamped, geometry_msgs_msg_dds__TwistStamped_)
SUPERION_WIRE_TYPE(msg::TrackState, superion_msgs_msg_dds__TrackState_)
SUPERION_WIRE_TYPE(msg::IbvsState, superion_msgs_msg_dds__IbvsState_)
SUPERION_WIRE_TYPE(msg::RecognitionState, superion_msgs_msg_dds__RecognitionState_)
SUPERION_WIRE_TYPE(msg::OperatorCommand, superion_msgs_msg_dds__OperatorCommand_)
SUPERION_WIRE_TYPE(msg::CommandAck, superion_msgs_msg_dds__CommandAck_)
SUPERION_WIRE_TYPE(msg::VehicleNavigation, superion_msgs_msg_dds__VehicleNavigation_)
SUPERION_WIRE_TYPE(msg::Heartbeat, superion_msgs_msg_dds__Heartbeat_)
SUPERION_WIRE_TYPE(msg::BodyVelocityReq, superion_msgs_msg_dds__BodyVelocityReq_)
#undef SUPERION_WIRE_TYPE

// The list of every topic type, for explicit instantiation: X(cpp type).
#define SUPERION_FOR_EACH_WIRE_TYPE(X) \
  X(msg::Image)                        \
  X(msg::CompressedImage)              \
  X(msg::PointCloud2)                  \
  X(msg::Range)                        \
  X(msg::PoseStamped)                  \
  X(msg::TwistStamped)                 \
  X(msg::TrackState)                   \
  X(msg::IbvsState)                    \
  X(msg::RecognitionState)             \
  X(msg::OperatorCommand)              \
  X(msg::CommandAck)                   \
  X(msg::VehicleNavigation)            \
  X(msg::Heartbeat)                    \
  X(msg::BodyVelocityReq)

}  // namespace superion::transport::wire
