#include "superion/console/in_process_client.h"

#include <algorithm>
#include <memory>
#include <utility>

namespace superion::console {

Status InProcessEngineClient::send(const msg::OperatorCommand& command) {
  const std::lock_guard lock(mutex_);
  if (!send_failure_.empty()) return Status::error(send_failure_);
  sent_.push_back(command);
  if (responder_) {
    if (auto ack = responder_(command)) pending_.acks.push_back(std::move(*ack));
  }
  arrived_.notify_all();
  return Status::ok();
}

EngineUpdates InProcessEngineClient::poll(std::chrono::milliseconds timeout) {
  std::unique_lock lock(mutex_);
  arrived_.wait_for(lock, timeout, [&] { return !pending_.empty(); });
  return std::exchange(pending_, EngineUpdates{});
}

void InProcessEngineClient::set_responder(Responder responder) {
  const std::lock_guard lock(mutex_);
  responder_ = std::move(responder);
}

void InProcessEngineClient::set_send_failure(std::string message) {
  const std::lock_guard lock(mutex_);
  send_failure_ = std::move(message);
}

void InProcessEngineClient::publish(const PreviewFrame& frame) {
  const std::lock_guard lock(mutex_);
  pending_.preview = frame;
  arrived_.notify_all();
}
void InProcessEngineClient::publish(const msg::TrackState& state) {
  const std::lock_guard lock(mutex_);
  pending_.track = state;
  arrived_.notify_all();
}
void InProcessEngineClient::publish(const msg::IbvsState& state) {
  const std::lock_guard lock(mutex_);
  pending_.ibvs = state;
  arrived_.notify_all();
}
void InProcessEngineClient::publish(const msg::RecognitionState& state) {
  const std::lock_guard lock(mutex_);
  pending_.recognition = state;
  arrived_.notify_all();
}
void InProcessEngineClient::publish(const msg::TwistStamped& velocity) {
  const std::lock_guard lock(mutex_);
  pending_.auv_velocity = velocity;
  arrived_.notify_all();
}
void InProcessEngineClient::publish(const msg::CommandAck& ack) {
  const std::lock_guard lock(mutex_);
  pending_.acks.push_back(ack);
  arrived_.notify_all();
}
void InProcessEngineClient::publish(const msg::Heartbeat& heartbeat) {
  const std::lock_guard lock(mutex_);
  pending_.heartbeats.push_back(heartbeat);
  arrived_.notify_all();
}

std::vector<msg::OperatorCommand> InProcessEngineClient::sent() const {
  const std::lock_guard lock(mutex_);
  return sent_;
}

Status InProcessEngineClient::announce(const msg::Heartbeat& heartbeat) {
  const std::lock_guard lock(mutex_);
  announced_.push_back(heartbeat);
  return Status::ok();
}

std::vector<msg::Heartbeat> InProcessEngineClient::announced() const {
  const std::lock_guard lock(mutex_);
  return announced_;
}

InProcessEngineClient::Responder engine_like_responder(std::string responder_name) {
  auto latched = std::make_shared<bool>(false);
  return [latched, name = std::move(responder_name)](const msg::OperatorCommand& c) -> std::optional<msg::CommandAck> {
    msg::CommandAck a;
    a.command_id = c.command_id;
    a.issuer = c.issuer;
    a.responder = name;
    a.accepted = true;
    switch (c.kind) {
      case msg::CommandKind::estop:
        *latched = true;
        a.reason = "e-stop latched: zero velocity; send reset to release";
        break;
      case msg::CommandKind::reset:
        *latched = false;
        a.reason = "e-stop released";
        break;
      case msg::CommandKind::engage_servo:
        if (*latched) {
          a.accepted = false;
          a.reason = "e-stop is latched: reset first";
        } else {
          a.reason = "servoing engaged";
        }
        break;
      default:
        a.reason = "ok";
        break;
    }
    return a;
  };
}

}  // namespace superion::console
