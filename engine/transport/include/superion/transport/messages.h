#pragma once
// C++ value types of every message that crosses the bus. They mirror the IDL in idl/ field for
// field (ROS 2 layouts for the standard types), own their memory with std::string/std::vector,
// and are all that code outside engine/transport sees: no generated type, no dds/dds.h.
// Strings and arrays bounded in the IDL are checked when written (bounds in kMax* constants).

#include <array>
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

namespace superion::msg {

// --- builtin_interfaces / std_msgs ---------------------------------------------------------
struct Time {
  std::int32_t sec = 0;
  std::uint32_t nanosec = 0;
  friend bool operator==(const Time&, const Time&) = default;
};

struct Header {
  Time stamp;
  std::string frame_id;
  friend bool operator==(const Header&, const Header&) = default;
};

// --- sensor_msgs -----------------------------------------------------------------------------
struct Image {
  Header header;
  std::uint32_t height = 0;
  std::uint32_t width = 0;
  std::string encoding;
  std::uint8_t is_bigendian = 0;
  std::uint32_t step = 0;  // bytes per row, >= width * bytes per pixel
  std::vector<std::uint8_t> data;
  friend bool operator==(const Image&, const Image&) = default;
};

struct CompressedImage {
  Header header;
  std::string format;  // "jpeg" or "png" (ROS image_transport may prefix "bgr8; ")
  std::vector<std::uint8_t> data;
  friend bool operator==(const CompressedImage&, const CompressedImage&) = default;
};

struct PointField {
  // sensor_msgs/PointField datatype constants.
  static constexpr std::uint8_t kInt8 = 1, kUint8 = 2, kInt16 = 3, kUint16 = 4, kInt32 = 5,
                                kUint32 = 6, kFloat32 = 7, kFloat64 = 8;
  std::string name;
  std::uint32_t offset = 0;
  std::uint8_t datatype = 0;
  std::uint32_t count = 1;
  friend bool operator==(const PointField&, const PointField&) = default;
};

struct PointCloud2 {
  Header header;
  std::uint32_t height = 1;  // 1 for an unorganized cloud
  std::uint32_t width = 0;
  std::vector<PointField> fields;
  bool is_bigendian = false;
  std::uint32_t point_step = 0;
  std::uint32_t row_step = 0;
  std::vector<std::uint8_t> data;
  bool is_dense = true;
  friend bool operator==(const PointCloud2&, const PointCloud2&) = default;
};

struct Range {
  static constexpr std::uint8_t kUltrasound = 0, kInfrared = 1;
  Header header;
  std::uint8_t radiation_type = kUltrasound;
  float field_of_view = 0.0F;
  float min_range = 0.0F;
  float max_range = 0.0F;
  float range = 0.0F;
  friend bool operator==(const Range&, const Range&) = default;
};

// --- geometry_msgs ---------------------------------------------------------------------------
struct Vector3 {
  double x = 0, y = 0, z = 0;
  friend bool operator==(const Vector3&, const Vector3&) = default;
};
struct Point {
  double x = 0, y = 0, z = 0;
  friend bool operator==(const Point&, const Point&) = default;
};
struct Quaternion {
  double x = 0, y = 0, z = 0, w = 1;
  friend bool operator==(const Quaternion&, const Quaternion&) = default;
};
struct Pose {
  Point position;
  Quaternion orientation;
  friend bool operator==(const Pose&, const Pose&) = default;
};
struct PoseStamped {
  Header header;
  Pose pose;
  friend bool operator==(const PoseStamped&, const PoseStamped&) = default;
};
struct Twist {
  Vector3 linear;
  Vector3 angular;
  friend bool operator==(const Twist&, const Twist&) = default;
};
struct TwistStamped {
  Header header;
  Twist twist;
  friend bool operator==(const TwistStamped&, const TwistStamped&) = default;
};

// --- superion_msgs -----------------------------------------------------------------------------
inline constexpr std::size_t kMaxIdLength = 64;      // model_id, issuer, responder, process
inline constexpr std::size_t kMaxRoleLength = 16;    // target_role, role
inline constexpr std::size_t kMaxNameLength = 32;    // vehicle, pipeline name
inline constexpr std::size_t kMaxReasonLength = 256; // reason, last_error
inline constexpr std::size_t kMaxPipelines = 8;

struct ImagePoint {
  float x = 0, y = 0;
  friend bool operator==(const ImagePoint&, const ImagePoint&) = default;
};
struct ImageBox {
  float x = 0, y = 0, width = 0, height = 0;
  friend bool operator==(const ImageBox&, const ImageBox&) = default;
};

// hold: the box is predicted, the target not seen on this frame (a cover), for a bounded time.
enum class TrackMode : std::uint8_t { detect = 0, track = 1, lost = 2, hold = 3 };

struct TrackState {
  Header header;  // stamp: the stamp of the frame this was computed on
  TrackMode mode = TrackMode::detect;
  std::array<ImagePoint, 4> corners{};  // TL, TR, BR, BL
  ImageBox box;                         // minimal upright box of the corners, clipped
  std::uint32_t image_width = 0;
  std::uint32_t image_height = 0;
  std::uint32_t inliers = 0;
  std::uint32_t matches = 0;
  float phog_distance = std::numeric_limits<float>::quiet_NaN();
  float tracker_confidence = std::numeric_limits<float>::quiet_NaN();
  float processing_time_ms = 0;
  friend bool operator==(const TrackState&, const TrackState&) = default;
};

// Bits of IbvsState::saturated_axes.
enum Axis : std::uint8_t {
  kAxisSurge = 1, kAxisSway = 2, kAxisHeave = 4, kAxisRoll = 8, kAxisPitch = 16, kAxisYaw = 32
};

struct IbvsState {
  Header header;
  std::array<ImagePoint, 4> features{};  // s
  std::array<ImagePoint, 4> desired{};   // s*
  std::array<float, 8> error{};          // e = s - s*, pixels
  float error_norm = 0;
  Twist velocity;  // robot frame
  bool engaged = false;
  std::uint8_t saturated_axes = 0;
  bool appearance_update = false;
  float condition_number = std::numeric_limits<float>::quiet_NaN();
  friend bool operator==(const IbvsState&, const IbvsState&) = default;
};

enum class RecognitionMode : std::uint8_t { not_detected = 0, detected = 1, tracking = 2 };

struct RecognitionState {
  Header header;  // frame_id: frame of pose
  RecognitionMode mode = RecognitionMode::not_detected;
  std::string model_id;
  float fitness_m = std::numeric_limits<float>::quiet_NaN();
  Pose pose;
  std::uint32_t pose_seq = 0;
  std::uint32_t consecutive_failures = 0;
  bool grasp_confirmed = false;
  friend bool operator==(const RecognitionState&, const RecognitionState&) = default;
};

enum class CommandKind : std::uint8_t {
  select_roi = 0,
  engage_servo = 1,
  disengage_servo = 2,
  estop = 3,
  reset = 4,
  select_model = 5,
  confirm_grasp = 6,
  reject_grasp = 7,
};

struct OperatorCommand {
  Header header;
  std::uint64_t command_id = 0;
  std::string issuer;
  std::string target_role;  // "auv", "hrov", or empty for every engine
  CommandKind kind = CommandKind::estop;
  ImageBox roi;          // select_roi
  Time roi_frame_stamp;  // select_roi: stamp of the frame the ROI was drawn on
  std::string model_id;  // select_model
  std::uint32_t pose_seq = 0;  // confirm_grasp / reject_grasp
  friend bool operator==(const OperatorCommand&, const OperatorCommand&) = default;
};

struct CommandAck {
  Header header;
  std::uint64_t command_id = 0;
  std::string issuer;
  std::string responder;
  bool accepted = false;
  std::string reason;
  friend bool operator==(const CommandAck&, const CommandAck&) = default;
};

struct VehicleNavigation {
  Header header;
  std::string vehicle;
  Pose pose;  // T_world_robot
  float altitude_m = std::numeric_limits<float>::quiet_NaN();
  Twist velocity;  // robot frame
  friend bool operator==(const VehicleNavigation&, const VehicleNavigation&) = default;
};

// COLA2-style body velocity request (cola2_msgs/BodyVelocityReq and its GoalDescriptor,
// Bool6Axis): the vehicle controller arbitrates by goal.priority, ignores disabled axes.
struct GoalDescriptor {
  static constexpr std::uint32_t kPriorityNormal = 10;
  std::string requester;  // at most kMaxIdLength
  std::uint32_t priority = kPriorityNormal;
  friend bool operator==(const GoalDescriptor&, const GoalDescriptor&) = default;
};
struct Bool6Axis {
  bool x = false, y = false, z = false, roll = false, pitch = false, yaw = false;
  friend bool operator==(const Bool6Axis&, const Bool6Axis&) = default;
};
struct BodyVelocityReq {
  Header header;  // stamp: publication time; frame_id: base_link
  GoalDescriptor goal;
  Twist twist;    // body frame
  Bool6Axis disable_axis;  // true: not controlled by this request
  friend bool operator==(const BodyVelocityReq&, const BodyVelocityReq&) = default;
};

struct PipelineRate {
  std::string name;
  float rate_hz = 0;
  friend bool operator==(const PipelineRate&, const PipelineRate&) = default;
};

struct Heartbeat {
  Header header;
  std::string process;
  std::string role;
  std::uint64_t seq = 0;
  double uptime_s = 0;
  std::vector<PipelineRate> pipelines;  // at most kMaxPipelines
  std::string last_error;
  friend bool operator==(const Heartbeat&, const Heartbeat&) = default;
};

}  // namespace superion::msg
