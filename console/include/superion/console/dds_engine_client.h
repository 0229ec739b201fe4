#pragma once
// The engine link over DDS: an OperatorCommand writer, and readers of every state the console
// shows, with the QoS of topics.h (state topics are transient-local, so a console that starts
// late shows the current state at once). Preview JPEGs are decoded here, at the boundary.

#include <memory>

#include "superion/console/engine_client.h"

namespace superion::transport {
class Participant;
}

namespace superion::console {

class DdsEngineClient final : public EngineClient {
 public:
  explicit DdsEngineClient(transport::Participant& participant);
  ~DdsEngineClient() override;

  Status send(const msg::OperatorCommand& command) override;
  Status announce(const msg::Heartbeat& heartbeat) override;
  EngineUpdates poll(std::chrono::milliseconds timeout) override;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace superion::console
