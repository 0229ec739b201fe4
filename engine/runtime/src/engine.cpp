#include "superion/runtime/engine.h"

#include <map>
#include <thread>

#include "auv_pipeline.h"
#include "engine_context.h"
#include "hrov_pipeline.h"
#include "operator_guard.h"
#include "superion/transport/validation.h"
#include "wire_mapping.h"

namespace superion::runtime {

struct Engine::Impl {
  EngineContext ctx;
  std::unique_ptr<AuvPipeline> auv;
  std::unique_ptr<HrovPipeline> hrov;
  transport::Reader<msg::OperatorCommand> commands;
  transport::Writer<msg::Heartbeat> heartbeat;
  transport::Reader<msg::Heartbeat> consoles;  // the consoles' heartbeats (operator presence)
  CommandRateLimiter limiter;
  OperatorPresence presence;
  std::uint64_t watchdog_command_id = 0;
  // Commands already answered, by issuer and id: a repeated command (a retransmission, a console
  // that sends again) is answered again and never applied twice.
  std::map<std::pair<std::string, std::uint64_t>, std::pair<bool, std::string>> answered;
  std::chrono::steady_clock::time_point start = std::chrono::steady_clock::now();

  Impl(const EngineConfig& config, transport::Participant& participant)
      : ctx(config, participant),
        commands(participant, transport::topics::kOperatorCommand, transport::Qos::command()),
        heartbeat(participant, transport::topics::kHeartbeat, transport::Qos::state()),
        consoles(participant, transport::topics::kHeartbeat, transport::Qos::state(8)),
        limiter(config.max_commands_per_s),
        presence(config.operator_timeout_s) {
    if (config.auv) auv = std::make_unique<AuvPipeline>(ctx);
    if (config.hrov) hrov = std::make_unique<HrovPipeline>(ctx);
  }

  bool for_us(const msg::OperatorCommand& c) const {
    if (c.target_role.empty()) return true;
    return (c.target_role == "auv" && auv) || (c.target_role == "hrov" && hrov);
  }

  void dispatch(const msg::OperatorCommand& c) {
    using K = msg::CommandKind;
    if (!for_us(c)) return;  // another engine answers it
    const auto key = std::make_pair(c.issuer, c.command_id);
    if (const auto it = answered.find(key); it != answered.end()) {
      ctx.ack(c, it->second.first, "duplicate of an answered command: " + it->second.second);
      return;
    }
    const auto remember = [&](bool ok, const std::string& why) {
      answered[key] = {ok, why};
      if (answered.size() > 4096) answered.erase(answered.begin());
    };
    if (c.kind == K::engage_servo) presence.engaged(c.issuer);
    if (c.kind == K::disengage_servo || c.kind == K::select_roi) presence.released();
    switch (c.kind) {
      case K::estop:
        // Latch first, then stop: every velocity published from now on is zero.
        ctx.estop = true;
        if (auv) auv->publish_zero_velocity("e-stop");
        ctx.ack(c, true, "e-stop latched: zero velocity; send reset to release");
        remember(true, "e-stop");
        return;
      case K::reset:
        ctx.estop = false;
        ctx.ack(c, true, "e-stop released; servoing stays disengaged until engaged");
        remember(true, "reset");
        return;
      case K::select_roi:
      case K::engage_servo:
      case K::disengage_servo:
        if (!auv) {
          ctx.ack(c, false, "this engine has no AUV role");
          remember(false, "no AUV role");
          return;
        }
        auv->inbox().push(c);
        remember(true, "forwarded to the AUV pipeline");
        return;
      case K::select_model:
      case K::confirm_grasp:
      case K::reject_grasp:
        if (!hrov) {
          ctx.ack(c, false, "this engine has no H-ROV role");
          remember(false, "no H-ROV role");
          return;
        }
        hrov->inbox().push(c);
        remember(true, "forwarded to the H-ROV pipeline");
        return;
    }
    ctx.ack(c, false, "unknown command kind");
  }

  // Everything waiting, e-stops first (an e-stop behind a flood is applied before the flood),
  // then the rest in arrival order, each issuer within its rate.
  void command_loop() {
    std::vector<transport::Sample<msg::OperatorCommand>> batch;
    std::vector<transport::Sample<msg::Heartbeat>> beats;
    transport::WaitSet wake(ctx.participant);
    wake.attach(commands);
    wake.attach(consoles);
    std::uint64_t rejected_seen = 0;
    auto next_report = std::chrono::steady_clock::now();
    while (!ctx.stopping) {
      wake.wait(std::chrono::milliseconds(100));
      const auto now = std::chrono::steady_clock::now();
      beats.clear();
      consoles.take(beats, 256);
      for (const auto& b : beats) {
        if (b.data.role == "console") presence.heard(b.data.process, now);
      }
      batch.clear();
      while (commands.take(batch, 1024) > 0 && batch.size() < 8192) {
      }
      for (const auto& s : batch) {
        if (s.data.kind == msg::CommandKind::estop) dispatch(s.data);
      }
      for (const auto& s : batch) {
        if (s.data.kind == msg::CommandKind::estop) continue;
        if (limiter.admit(s.data.issuer, now)) dispatch(s.data);
      }
      if (const auto silent = presence.silent(now)) disengage_for_silence(*silent);
      if (commands.rejected_count() != rejected_seen) {
        rejected_seen = commands.rejected_count();
        ctx.report_error("malformed operator command rejected: " + commands.last_rejection());
      }
      if (now >= next_report) {
        if (const auto flood = limiter.take_report()) ctx.report_error(*flood);
        next_report = now + std::chrono::seconds(1);
      }
    }
  }

  // The console that engaged servoing fell silent: the engine disengages on its own behalf.
  void disengage_for_silence(const std::string& issuer) {
    ctx.report_error("operator console '" + issuer + "' silent for more than " +
                     std::to_string(ctx.config.operator_timeout_s) + " s: servoing disengaged");
    if (!auv) return;
    msg::OperatorCommand c;
    c.issuer = "engine-operator-watchdog";
    c.command_id = ++watchdog_command_id;
    c.kind = msg::CommandKind::disengage_servo;
    c.header.stamp = to_time_msg(wall_ns());
    auv->inbox().push(c);
    auv->publish_zero_velocity("operator silent");
  }

  void heartbeat_loop() {
    std::uint64_t seq = 0;
    const auto period = std::chrono::duration<double>(1.0 / ctx.config.heartbeat_rate_hz);
    while (!ctx.stopping) {
      msg::Heartbeat h;
      h.header.stamp = to_time_msg(wall_ns());
      h.process = ctx.config.name.substr(0, msg::kMaxIdLength);
      h.role = auv && hrov ? "auv+hrov" : (auv ? "auv" : "hrov");
      h.seq = ++seq;
      h.uptime_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      if (auv) {
        h.pipelines.push_back({"camera", auv->frame_rate()});
        h.pipelines.push_back({"control", auv->control_rate()});
      }
      if (hrov) h.pipelines.push_back({"cloud", hrov->cloud_rate()});
      h.pipelines.push_back({ctx.estop ? "estop_latched" : "estop_clear", ctx.estop ? 1.0F : 0.0F});
      h.last_error = ctx.error();
      heartbeat.write(h);
      const auto until = std::chrono::steady_clock::now() + std::chrono::duration_cast<std::chrono::steady_clock::duration>(period);
      while (!ctx.stopping && std::chrono::steady_clock::now() < until) std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
  }
};

Engine::Engine(const EngineConfig& config, transport::Participant& participant) {
  config.validate();
  impl_ = std::make_unique<Impl>(config, participant);
}

Engine::~Engine() = default;

void Engine::run(const std::atomic<bool>& stop) {
  auto& im = *impl_;
  std::vector<std::thread> threads;
  threads.emplace_back([&] { im.command_loop(); });
  threads.emplace_back([&] { im.heartbeat_loop(); });
  if (im.auv) threads.emplace_back([&] { im.auv->run(); });
  if (im.hrov) threads.emplace_back([&] { im.hrov->run(); });
  spdlog::info("{} running: {}{}", im.ctx.config.name, im.auv ? "AUV " : "", im.hrov ? "H-ROV" : "");
  while (!stop) std::this_thread::sleep_for(std::chrono::milliseconds(50));
  im.ctx.stopping = true;
  for (auto& t : threads) t.join();
  if (im.auv) im.auv->publish_zero_velocity("shutdown");
  spdlog::info("{} stopped", im.ctx.config.name);
}

}  // namespace superion::runtime
