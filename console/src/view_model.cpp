#include "superion/console/view_model.h"

#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace superion::console {
namespace {

std::string format_box(const msg::ImageBox& b) {
  char text[96];
  std::snprintf(text, sizeof text, "roi %.0f %.0f %.0f %.0f", static_cast<double>(b.x), static_cast<double>(b.y),
                static_cast<double>(b.width), static_cast<double>(b.height));
  return text;
}

// "#12": built by appending (GCC 12 warns falsely, -Wrestrict, on "#" + std::string).
std::string command_tag(std::uint64_t id) {
  std::string tag(1, '#');
  tag += std::to_string(id);
  return tag;
}

bool role_has(const std::string& role, const char* vehicle) { return role.find(vehicle) != std::string::npos; }

// The engine's heartbeat carries the e-stop latch as a pseudo-pipeline (engine.cpp).
std::optional<bool> estop_from(const msg::Heartbeat& h) {
  for (const auto& p : h.pipelines) {
    if (p.name == "estop_latched") return true;
    if (p.name == "estop_clear") return false;
  }
  return std::nullopt;
}

}  // namespace

void ViewModelConfig::validate() const {
  if (issuer.empty() || issuer.size() > msg::kMaxIdLength)
    throw std::invalid_argument("console.issuer must have 1.." + std::to_string(msg::kMaxIdLength) + " characters");
  if (link_timeout_ms < 100 || link_timeout_ms > 600000)
    throw std::invalid_argument("console.link_timeout_ms must be in [100, 600000]");
  if (ack_timeout_ms < 100 || ack_timeout_ms > 600000)
    throw std::invalid_argument("console.ack_timeout_ms must be in [100, 600000]");
  if (heartbeat_period_ms != 0 && (heartbeat_period_ms < 100 || heartbeat_period_ms > 10000))
    throw std::invalid_argument("console.heartbeat_period_ms must be 0 (none) or in [100, 10000]");
  if (log_capacity < 10 || log_capacity > 100000)
    throw std::invalid_argument("console.log_capacity must be in [10, 100000]");
  if (camera_width_px < 0 || camera_height_px < 0 || camera_width_px > 16384 || camera_height_px > 16384 ||
      (camera_width_px == 0) != (camera_height_px == 0))
    throw std::invalid_argument("console.camera_width_px/camera_height_px must both be 0 (unknown) or in [1, 16384]");
}

const char* to_string(LinkState state) {
  switch (state) {
    case LinkState::never_seen: return "NO ENGINE";
    case LinkState::up: return "UP";
    case LinkState::lost: return "LOST";
  }
  return "?";
}

double VehicleLink::age_s(Clock::time_point now) const {
  if (state == LinkState::never_seen) return std::numeric_limits<double>::infinity();
  return std::chrono::duration<double>(now - last_heartbeat).count();
}

ViewModel::ViewModel(EngineClient& client, ViewModelConfig config) : client_(client), config_(std::move(config)) {
  config_.validate();
}

void ViewModel::add_log(Severity severity, std::string text, Clock::time_point now) {
  log_.push_back({now, severity, std::move(text)});
  while (log_.size() > config_.log_capacity) log_.pop_front();
}

void ViewModel::apply(const EngineUpdates& u, Clock::time_point now) {
  if (u.preview) preview_ = Timed<PreviewFrame>{*u.preview, now};
  if (u.track) track_ = Timed<msg::TrackState>{*u.track, now};
  if (u.ibvs) ibvs_ = Timed<msg::IbvsState>{*u.ibvs, now};
  if (u.auv_velocity) velocity_ = Timed<msg::TwistStamped>{*u.auv_velocity, now};
  if (u.recognition) recognition_ = Timed<msg::RecognitionState>{*u.recognition, now};
  for (const auto& h : u.heartbeats) on_heartbeat(h, now);
  for (const auto& a : u.acks) on_ack(a, now);
  for (const auto& e : u.errors) add_log(Severity::warning, e, now);
  tick(now);
}

void ViewModel::on_heartbeat(const msg::Heartbeat& h, Clock::time_point now) {
  const auto touch = [&](VehicleLink& link, const char* name) {
    if (link.state == LinkState::lost) add_log(Severity::info, std::string(name) + " link restored (" + h.process + ")", now);
    if (link.state == LinkState::never_seen) add_log(Severity::info, std::string(name) + " engine " + h.process + " is up", now);
    link.state = LinkState::up;
    link.last_heartbeat = now;
    link.heartbeat = h;
  };
  if (role_has(h.role, "auv")) touch(auv_link_, "AUV");
  if (role_has(h.role, "hrov")) touch(hrov_link_, "H-ROV");
  if (const auto latched = estop_from(h)) estop_latched_ = *latched;
  auto& seen = last_errors_[h.process];
  if (!h.last_error.empty() && h.last_error != seen) add_log(Severity::error, h.process + ": " + h.last_error, now);
  seen = h.last_error;
}

void ViewModel::age_link(VehicleLink& link, const char* name, Clock::time_point now) {
  if (link.state != LinkState::up) return;
  const double age_s = link.age_s(now);
  if (age_s * 1000.0 > static_cast<double>(config_.link_timeout_ms)) {
    link.state = LinkState::lost;
    char text[96];
    std::snprintf(text, sizeof text, "%s link LOST: no heartbeat for %.1f s", name, age_s);
    add_log(Severity::error, text, now);
  }
}

void ViewModel::tick(Clock::time_point now) {
  announce(now);
  age_link(auv_link_, "AUV", now);
  age_link(hrov_link_, "H-ROV", now);
  for (auto it = pending_.begin(); it != pending_.end();) {
    if (now - it->second.sent > std::chrono::milliseconds(config_.ack_timeout_ms)) {
      add_log(Severity::warning, command_tag(it->first) + " " + it->second.what + ": no answer", now);
      if (last_outcome_ && last_outcome_->command_id == it->first) last_outcome_->kind = CommandOutcome::Kind::unanswered;
      it = pending_.erase(it);
    } else {
      ++it;
    }
  }
}

void ViewModel::on_ack(const msg::CommandAck& a, Clock::time_point now) {
  // Acks are transient-local and shared by every console: only ours, and only of this run.
  if (a.issuer != config_.issuer) return;
  const auto kind = kinds_.find(a.command_id);
  if (kind == kinds_.end()) return;
  std::string what = "?";
  if (const auto p = pending_.find(a.command_id); p != pending_.end()) {
    what = p->second.what;
    pending_.erase(p);
  } else if (last_outcome_ && last_outcome_->command_id == a.command_id) {
    what = last_outcome_->what;
  }
  add_log(a.accepted ? Severity::info : Severity::warning,
          command_tag(a.command_id) + " " + what + (a.accepted ? ": accepted by " : ": REFUSED by ") +
              a.responder + (a.reason.empty() ? "" : " - " + a.reason),
          now);
  if (a.accepted && kind->second == msg::CommandKind::estop) estop_latched_ = true;
  if (a.accepted && kind->second == msg::CommandKind::reset) estop_latched_ = false;
  if (last_outcome_ && last_outcome_->command_id == a.command_id) {
    last_outcome_->kind = a.accepted ? CommandOutcome::Kind::accepted : CommandOutcome::Kind::refused;
    last_outcome_->reason = a.reason;
    last_outcome_->responder = a.responder;
  }
}

void ViewModel::announce(Clock::time_point now) {
  if (config_.heartbeat_period_ms == 0) return;
  if (announce_seq_ == 0) started_ = now;
  if (announce_seq_ > 0 && now < next_announce_) return;
  next_announce_ = now + std::chrono::milliseconds(config_.heartbeat_period_ms);
  msg::Heartbeat h;
  const auto ns =
      std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::system_clock::now().time_since_epoch()).count();
  h.header.stamp = {static_cast<std::int32_t>(ns / 1000000000), static_cast<std::uint32_t>(ns % 1000000000)};
  h.header.frame_id = "console";
  h.process = config_.issuer;
  h.role = "console";
  h.seq = ++announce_seq_;
  h.uptime_s = std::chrono::duration<double>(now - started_).count();
  const Status s = client_.announce(h);
  // Said once per failure streak, not every period.
  if (!s && !announce_failing_) add_log(Severity::error, "console heartbeat not sent: " + s.message(), now);
  announce_failing_ = !s;
}

Status ViewModel::send(msg::OperatorCommand c, std::string what, Clock::time_point now) {
  c.command_id = next_command_id_++;
  c.issuer = config_.issuer;
  const auto wall = std::chrono::system_clock::now().time_since_epoch();
  const auto ns = std::chrono::duration_cast<std::chrono::nanoseconds>(wall).count();
  c.header.stamp = {static_cast<std::int32_t>(ns / 1000000000), static_cast<std::uint32_t>(ns % 1000000000)};
  c.header.frame_id = "console";
  const Status sent = client_.send(c);
  last_outcome_ = CommandOutcome{c.command_id, what, CommandOutcome::Kind::waiting, {}, {}};
  if (!sent) {
    last_outcome_->kind = CommandOutcome::Kind::send_failed;
    last_outcome_->reason = sent.message();
    add_log(Severity::error, command_tag(c.command_id) + " " + what + ": not sent: " + sent.message(), now);
    return sent;
  }
  kinds_[c.command_id] = c.kind;
  pending_[c.command_id] = PendingCommand{c.command_id, what, now};
  add_log(Severity::info, command_tag(c.command_id) + " " + what + " sent", now);
  return Status::ok();
}

std::optional<std::pair<int, int>> ViewModel::camera_size_px() const {
  if (track_ && track_->value.image_width > 0 && track_->value.image_height > 0)
    return std::pair{static_cast<int>(track_->value.image_width), static_cast<int>(track_->value.image_height)};
  if (config_.camera_width_px > 0) return std::pair{config_.camera_width_px, config_.camera_height_px};
  return std::nullopt;
}

Status ViewModel::select_roi(const msg::ImageBox& roi, Clock::time_point now) {
  const auto fail = [&](const std::string& why) {
    add_log(Severity::warning, "ROI not sent: " + why, now);
    return Status::error(why);
  };
  if (!std::isfinite(roi.x) || !std::isfinite(roi.y) || !std::isfinite(roi.width) || !std::isfinite(roi.height))
    return fail("ROI coordinates must be finite numbers");
  if (roi.width < 2 || roi.height < 2) return fail("ROI must be at least 2x2 pixels");
  if (roi.x < 0 || roi.y < 0) return fail("ROI must start inside the image (x, y >= 0)");
  if (const auto size = camera_size_px()) {
    if (roi.x + roi.width > static_cast<float>(size->first) || roi.y + roi.height > static_cast<float>(size->second))
      return fail("ROI goes past the " + std::to_string(size->first) + "x" + std::to_string(size->second) + " image");
  }
  msg::OperatorCommand c;
  c.kind = msg::CommandKind::select_roi;
  c.target_role = "auv";
  c.roi = roi;
  // The frame it was drawn on: the preview shown now (its stamp is the full frame's); none shown
  // yet: stamp 0, which the engine reads as "the newest frame".
  if (preview_) c.roi_frame_stamp = preview_->value.stamp;
  return send(c, format_box(roi), now);
}

Status ViewModel::select_roi_on_preview(const msg::ImageBox& p, Clock::time_point now) {
  if (!preview_) {
    add_log(Severity::warning, "ROI not sent: no preview frame shown yet", now);
    return Status::error("no preview frame shown yet");
  }
  const auto size = camera_size_px();
  if (!size) {
    add_log(Severity::warning, "ROI not sent: full camera frame size unknown (use --camera-size or :roi)", now);
    return Status::error("full camera frame size unknown");
  }
  const float sx = static_cast<float>(size->first) / static_cast<float>(preview_->value.width);
  const float sy = static_cast<float>(size->second) / static_cast<float>(preview_->value.height);
  msg::ImageBox full{std::round(p.x * sx), std::round(p.y * sy), std::round(p.width * sx), std::round(p.height * sy)};
  // Rounding may push the far edge one pixel past the image: pull it back in.
  full.width = std::min(full.width, static_cast<float>(size->first) - full.x);
  full.height = std::min(full.height, static_cast<float>(size->second) - full.y);
  return select_roi(full, now);
}

Status ViewModel::engage(Clock::time_point now) {
  msg::OperatorCommand c;
  c.kind = msg::CommandKind::engage_servo;
  c.target_role = "auv";
  return send(c, "engage", now);
}

Status ViewModel::disengage(Clock::time_point now) {
  msg::OperatorCommand c;
  c.kind = msg::CommandKind::disengage_servo;
  c.target_role = "auv";
  return send(c, "disengage", now);
}

Status ViewModel::estop(Clock::time_point now) {
  armed_.reset();
  msg::OperatorCommand c;
  c.kind = msg::CommandKind::estop;  // target_role empty: every engine stops
  return send(c, "E-STOP", now);
}

Status ViewModel::reset(Clock::time_point now) {
  msg::OperatorCommand c;
  c.kind = msg::CommandKind::reset;
  return send(c, "reset", now);
}

Status ViewModel::select_model(const std::string& model_id, Clock::time_point now) {
  if (model_id.empty() || model_id.size() > msg::kMaxIdLength) {
    const std::string why = "model name must have 1.." + std::to_string(msg::kMaxIdLength) + " characters";
    add_log(Severity::warning, "model not sent: " + why, now);
    return Status::error(why);
  }
  msg::OperatorCommand c;
  c.kind = msg::CommandKind::select_model;
  c.target_role = "hrov";
  c.model_id = model_id;
  return send(c, "model " + model_id, now);
}

Status ViewModel::arm_grasp_decision(bool confirm, Clock::time_point now) {
  if (!recognition_ || recognition_->value.mode == msg::RecognitionMode::not_detected ||
      recognition_->value.pose_seq == 0) {
    add_log(Severity::warning, "no grasp pose to decide on", now);
    return Status::error("no grasp pose shown");
  }
  armed_ = ArmedGraspDecision{confirm, recognition_->value.pose_seq};
  add_log(Severity::info,
          std::string(confirm ? "CONFIRM" : "REJECT") + " grasp pose " + std::to_string(armed_->pose_seq) +
              "? press y to send, any other key cancels",
          now);
  return Status::ok();
}

Status ViewModel::answer_grasp_decision(bool yes, Clock::time_point now) {
  if (!armed_) return Status::error("no grasp decision armed");
  const ArmedGraspDecision decision = *armed_;
  armed_.reset();
  if (!yes) {
    add_log(Severity::info, "grasp decision cancelled", now);
    return Status::ok();
  }
  // The decision names the pose the operator looked at when arming; the engine refuses it when
  // that pose is no longer recent. A target lost meanwhile cancels here already.
  if (!recognition_ || recognition_->value.mode == msg::RecognitionMode::not_detected) {
    add_log(Severity::warning, "target no longer recognised: grasp decision not sent", now);
    return Status::error("target no longer recognised");
  }
  msg::OperatorCommand c;
  c.kind = decision.confirm ? msg::CommandKind::confirm_grasp : msg::CommandKind::reject_grasp;
  c.target_role = "hrov";
  c.pose_seq = decision.pose_seq;
  return send(c, std::string(decision.confirm ? "confirm" : "reject") + " pose " + std::to_string(decision.pose_seq), now);
}

}  // namespace superion::console
