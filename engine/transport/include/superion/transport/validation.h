#pragma once
// What a received message must satisfy before anything uses it. The readers call these on every
// sample; the conversions call them too, so a message built by hand is checked the same way.

#include "superion/common/result.h"
#include "superion/transport/messages.h"

namespace superion::transport {

// Bytes per pixel of a supported encoding (mono8, bgr8, rgb8, bgra8, rgba8, mono16, 16UC1,
// 32FC1, 8UC1, 8UC3); 0 when the encoding is not supported.
int bytes_per_pixel(const std::string& encoding);

// Byte size of a PointField datatype; 0 when unknown.
int datatype_size(std::uint8_t datatype);

Status validate(const msg::Image& image);
Status validate(const msg::CompressedImage& image);
Status validate(const msg::PointCloud2& cloud);
Status validate(const msg::Range& range);
Status validate(const msg::TrackState& state);
Status validate(const msg::IbvsState& state);
Status validate(const msg::RecognitionState& state);
Status validate(const msg::OperatorCommand& command);
Status validate(const msg::CommandAck& ack);
Status validate(const msg::VehicleNavigation& nav);
Status validate(const msg::Heartbeat& heartbeat);
Status validate(const msg::PoseStamped& pose);
Status validate(const msg::TwistStamped& twist);
Status validate(const msg::BodyVelocityReq& request);

// Limits on payloads that a reader accepts (a flood of oversize samples must not exhaust memory).
inline constexpr std::uint64_t kMaxImageBytes = 64ULL << 20;   // 64 MiB
inline constexpr std::uint64_t kMaxCloudBytes = 256ULL << 20;  // 256 MiB
inline constexpr std::uint32_t kMaxImageSide = 16384;

}  // namespace superion::transport
