#pragma once
// The in-process twin of the engine link, for tests and demos: commands sent are recorded (and
// optionally answered by a responder), and the test publishes states, heartbeats and acks into
// it as an engine would. Thread-safe, so a test may feed it from another thread.

#include <condition_variable>
#include <functional>
#include <mutex>

#include "superion/console/engine_client.h"

namespace superion::console {

class InProcessEngineClient final : public EngineClient {
 public:
  // Answers a command the moment it is sent; the ack is delivered by the next poll().
  using Responder = std::function<std::optional<msg::CommandAck>(const msg::OperatorCommand&)>;

  Status send(const msg::OperatorCommand& command) override;
  Status announce(const msg::Heartbeat& heartbeat) override;
  EngineUpdates poll(std::chrono::milliseconds timeout) override;

  void set_responder(Responder responder);
  // Makes every send() fail with this message (empty: sending works again).
  void set_send_failure(std::string message);

  // Engine side: queue what the next poll() returns.
  void publish(const PreviewFrame& frame);
  void publish(const msg::TrackState& state);
  void publish(const msg::IbvsState& state);
  void publish(const msg::RecognitionState& state);
  void publish(const msg::TwistStamped& velocity);
  void publish(const msg::CommandAck& ack);
  void publish(const msg::Heartbeat& heartbeat);

  // Every command sent so far, in order.
  [[nodiscard]] std::vector<msg::OperatorCommand> sent() const;
  // Every heartbeat the console announced, in order.
  [[nodiscard]] std::vector<msg::Heartbeat> announced() const;

 private:
  mutable std::mutex mutex_;
  std::condition_variable arrived_;
  EngineUpdates pending_;
  std::vector<msg::OperatorCommand> sent_;
  std::vector<msg::Heartbeat> announced_;
  Responder responder_;
  std::string send_failure_;
};

// A responder that answers like the engine does for the common cases: e-stop latches, reset
// releases, engage is refused while the e-stop is latched, everything else is accepted.
InProcessEngineClient::Responder engine_like_responder(std::string responder_name = "twin");

}  // namespace superion::console
