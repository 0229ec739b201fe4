#pragma once
// What the console needs from the engines, and nothing more: send an operator command, and take
// what arrived since the last look. One implementation talks DDS (DdsEngineClient), the other is
// an in-process twin for tests (InProcessEngineClient). The view-model sees only this interface.

#include <chrono>
#include <cstdint>
#include <optional>
#include <vector>

#include "superion/common/result.h"
#include "superion/transport/messages.h"

namespace superion::console {

// A decoded preview frame: 8-bit RGB, row-major, width * height * 3 bytes. stamp is the header
// stamp of the preview message, which is the stamp of the full camera frame it was scaled from.
struct PreviewFrame {
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> rgb;
  msg::Time stamp;
};

// Everything that arrived since the previous poll. State topics keep only their newest sample;
// acknowledgements and heartbeats keep every one, in arrival order.
struct EngineUpdates {
  std::optional<PreviewFrame> preview;
  std::optional<msg::TrackState> track;
  std::optional<msg::IbvsState> ibvs;
  std::optional<msg::TwistStamped> auv_velocity;
  std::optional<msg::RecognitionState> recognition;
  std::optional<msg::VehicleNavigation> auv_navigation;
  std::optional<msg::VehicleNavigation> hrov_navigation;
  std::vector<msg::CommandAck> acks;
  std::vector<msg::Heartbeat> heartbeats;
  std::vector<std::string> errors;  // transport-side problems (undecodable preview, rejected samples)

  [[nodiscard]] bool empty() const {
    return !preview && !track && !ibvs && !auv_velocity && !recognition && !auv_navigation &&
           !hrov_navigation && acks.empty() && heartbeats.empty() && errors.empty();
  }
};

class EngineClient {
 public:
  EngineClient() = default;
  EngineClient(const EngineClient&) = delete;
  EngineClient& operator=(const EngineClient&) = delete;
  virtual ~EngineClient() = default;

  // Publishes one command. A failure (a DDS error, a string too long) is a value.
  virtual Status send(const msg::OperatorCommand& command) = 0;

  // Publishes the console's own heartbeat (role "console"): engines supervise the operator's
  // presence with it and stop servoing when it stops (docs/safety.md).
  virtual Status announce(const msg::Heartbeat& heartbeat) = 0;

  // Returns what arrived since the previous call; waits up to timeout when nothing has yet.
  virtual EngineUpdates poll(std::chrono::milliseconds timeout) = 0;
};

}  // namespace superion::console
