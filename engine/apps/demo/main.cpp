// superion-demo: the whole system on the simulated world. Starts superion-sim and
// superion-engine, plays a scripted operator (draws the target's ROI, engages servoing, waits for
// the AUV to centre the target, confirms the H-ROV's grasp pose, presses the e-stop) and prints a
// mission summary (--json: one JSON object). Exit code 0 when every target of the mission is met.
#include <CLI/CLI.hpp>
#include <fmt/format.h>
#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <optional>
#include <set>
#include <thread>

#include "superion/common/logged_child.h"
#include "superion/transport/dds_config.h"
#include "superion/transport/participant.h"
#include "superion/transport/reader.h"
#include "superion/transport/stamps.h"
#include "superion/transport/topics.h"
#include "superion/transport/writer.h"

extern char** environ;

namespace {

using namespace superion;
using Clock = std::chrono::steady_clock;
using namespace std::chrono_literals;

std::int64_t wall_ns() { return transport::now_ns(); }

using Child = LoggedChild;

struct Summary {
  bool acquired = false;
  double time_to_acquire_s = NAN;
  bool ibvs_converged = false;
  double time_to_converge_s = NAN;
  double final_rms_px = NAN;
  bool recognition_found = false;
  double translation_error_mm = NAN;
  bool grasp_published_before_confirm = false;
  bool grasp_published_after_confirm = false;
  double estop_stop_latency_ms = NAN;
  bool nonzero_after_estop = false;
  // Camera frame (its stamp: when the camera published it) to the IBVS state of that frame
  // arriving here, which the engine publishes right after the velocity command.
  std::vector<double> frame_to_command_ms;
  std::vector<std::string> log;
};

template <class T>
std::optional<transport::Sample<T>> newest(transport::Reader<T>& r) {
  std::vector<transport::Sample<T>> batch;
  r.take(batch, 64);
  if (batch.empty()) return std::nullopt;
  return batch.back();
}

class Operator {
 public:
  explicit Operator(transport::Participant& p)
      : commands_(p, transport::topics::kOperatorCommand, transport::Qos::command()),
        acks_(p, transport::topics::kCommandAck, transport::topics::ack_qos()),
        truth_auv_(p, "rt/superion/sim/auv_target", transport::Qos::sensor(2)),
        truth_hrov_(p, "rt/superion/sim/hrov_target", transport::Qos::state()),
        track_(p, transport::topics::kAuvTrackState, transport::Qos::state()),
        ibvs_(p, transport::topics::kAuvIbvsState, transport::Qos::state()),
        recognition_(p, transport::topics::kHrovRecognitionState, transport::Qos::state()),
        grasp_(p, transport::topics::kHrovGraspPose, transport::Qos::state()),
        velocity_(p, transport::topics::kAuvVelocityCommand, transport::Qos::sensor(16)),
        preview_(p, transport::topics::kAuvPreview, transport::Qos::sensor(1)) {}

  // Sends a command and waits for its acknowledgement.
  std::optional<msg::CommandAck> send(msg::OperatorCommand c, std::chrono::milliseconds timeout) {
    c.command_id = ++id_;
    c.issuer = "superion-demo";
    c.header.stamp = transport::to_time_msg(wall_ns());
    if (!commands_.write(c)) return std::nullopt;
    const auto deadline = Clock::now() + timeout;
    std::vector<transport::Sample<msg::CommandAck>> batch;
    while (Clock::now() < deadline) {
      if (!acks_.wait(50ms)) continue;
      batch.clear();
      acks_.take(batch);
      for (const auto& a : batch) {
        if (a.data.command_id == c.command_id && a.data.issuer == c.issuer) return a.data;
      }
    }
    return std::nullopt;
  }

  Summary run(double timeout_s) {
    Summary s;
    const auto start = Clock::now();
    const auto deadline = start + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(timeout_s));
    const auto say = [&](const std::string& line) {
      s.log.push_back(fmt::format("{:6.1f} s  {}", std::chrono::duration<double>(Clock::now() - start).count(), line));
    };
    commands_.wait_for_readers(1, 20s);

    // The operator starts when the engine shows the camera (its preview arrives).
    while (Clock::now() < deadline && !preview_.wait(200ms)) {
    }
    say(Clock::now() < deadline ? "the engine shows the camera" : "no preview from the engine");

    // 1. The operator draws the ROI around the target on a frame where it is in view (again if
    //    the engine had not received that frame yet).
    std::optional<msg::CommandAck> roi_ack;
    for (int attempt = 0; attempt < 10 && Clock::now() < deadline && !(roi_ack && roi_ack->accepted); ++attempt) {
      roi_ack = select_roi(deadline);
      say("select ROI: " + (roi_ack ? std::string{roi_ack->accepted ? "accepted: " : "rejected: "} + roi_ack->reason : "no answer"));
      if (!(roi_ack && roi_ack->accepted)) std::this_thread::sleep_for(500ms);
    }
    if (!roi_ack || !roi_ack->accepted) return s;
    while (Clock::now() < deadline && !s.acquired) {
      track_.wait(200ms);
      if (auto t = newest(track_); t && t->data.mode != msg::TrackMode::lost) {
        s.acquired = true;
        s.time_to_acquire_s = std::chrono::duration<double>(Clock::now() - start).count();
      }
    }
    say(s.acquired ? "target acquired" : "target not acquired");
    if (!s.acquired) return s;

    // 2. Engage servoing; wait until the corner error is below 5 px RMS and stays there 2 s.
    msg::OperatorCommand engage;
    engage.kind = msg::CommandKind::engage_servo;
    engage.target_role = "auv";
    const auto engage_ack = send(engage, 5s);
    say("engage: " + (engage_ack ? engage_ack->reason : std::string{"no answer"}));
    const auto servo_start = Clock::now();
    const auto servo_deadline = std::min(deadline, servo_start + 30s);
    bool below = false;
    Clock::time_point below_since;
    std::set<std::int64_t> frames_commanded;
    while (Clock::now() < servo_deadline) {
      ibvs_.wait(200ms);
      check_grasp_before_confirm(s);
      std::vector<transport::Sample<msg::IbvsState>> states;
      ibvs_.take(states, 64);
      for (const auto& x : states) {
        if (!std::isfinite(x.data.error_norm)) continue;
        // The first state of a frame is its own step; a later one with the same stamp is a
        // watchdog repeat of that frame's features, not a frame -> command latency.
        const std::int64_t frame_ns = transport::to_ns(x.data.header.stamp);
        if (!frames_commanded.insert(frame_ns).second) continue;
        s.frame_to_command_ms.push_back(static_cast<double>(x.info.receive_timestamp_ns - frame_ns) / 1e6);
      }
      if (states.empty()) continue;
      auto st = std::optional<transport::Sample<msg::IbvsState>>{states.back()};
      if (!std::isfinite(st->data.error_norm)) continue;
      s.final_rms_px = st->data.error_norm / 2.0;  // RMS over the four corners = |e| / 2
      if (s.final_rms_px < 5.0) {
        if (!below) below_since = Clock::now();
        below = true;
        if (Clock::now() - below_since > 2s) {
          s.ibvs_converged = true;
          s.time_to_converge_s = std::chrono::duration<double>(below_since - servo_start).count();
          break;
        }
      } else {
        below = false;
      }
    }
    say(fmt::format("IBVS {} (RMS corner error {:.2f} px)", s.ibvs_converged ? "converged" : "did not converge", s.final_rms_px));

    // 3. Recognition: the pose is compared with the truth; no grasp pose may exist yet.
    std::optional<msg::RecognitionState> found;
    std::optional<msg::PoseStamped> hrov_truth;
    while (Clock::now() < deadline && (!found || !hrov_truth)) {
      recognition_.wait(200ms);
      check_grasp_before_confirm(s);
      if (auto t = newest(truth_hrov_)) hrov_truth = t->data;
      if (auto r = newest(recognition_); r && r->data.mode != msg::RecognitionMode::not_detected) found = r->data;
    }
    s.recognition_found = found.has_value();
    if (found && hrov_truth) {
      const auto& a = found->pose.position;
      const auto& b = hrov_truth->pose.position;
      s.translation_error_mm = 1000.0 * std::sqrt((a.x - b.x) * (a.x - b.x) + (a.y - b.y) * (a.y - b.y) + (a.z - b.z) * (a.z - b.z));
    }
    say(fmt::format("recognition {} (translation error {:.1f} mm)", s.recognition_found ? "found the target" : "found nothing",
                    s.translation_error_mm));
    check_grasp_before_confirm(s);

    // 4. The operator confirms the pose shown; the grasp pose must follow.
    if (found) {
      msg::OperatorCommand confirm;
      confirm.kind = msg::CommandKind::confirm_grasp;
      confirm.target_role = "hrov";
      confirm.pose_seq = found->pose_seq;
      // The newest pose is the one on screen: confirm that one.
      if (auto r = newest(recognition_)) confirm.pose_seq = r->data.pose_seq;
      const auto ack = send(confirm, 5s);
      say("confirm grasp: " + (ack ? std::string{ack->accepted ? "accepted: " : "rejected: "} + ack->reason : "no answer"));
      const auto until = Clock::now() + 3s;
      while (Clock::now() < until && !s.grasp_published_after_confirm) {
        grasp_.wait(100ms);
        if (newest(grasp_)) s.grasp_published_after_confirm = true;
      }
    }

    // 5. E-stop: the time from the command to the first zero velocity published after it.
    std::vector<transport::Sample<msg::TwistStamped>> drain;
    velocity_.take(drain, 1000);
    msg::OperatorCommand estop;
    estop.kind = msg::CommandKind::estop;
    const std::int64_t sent = wall_ns();
    if (!commands_.write([&] {
          estop.command_id = ++id_;
          estop.issuer = "superion-demo";
          return estop;
        }())) {
      say("e-stop could not be sent");
    }
    const auto until = Clock::now() + 2s;
    std::vector<transport::Sample<msg::TwistStamped>> v;
    while (Clock::now() < until) {
      if (!velocity_.wait(20ms)) continue;
      v.clear();
      velocity_.take(v);
      for (const auto& sample : v) {
        const auto& t = sample.data.twist;
        const bool zero = t.linear.x == 0 && t.linear.y == 0 && t.linear.z == 0 && t.angular.x == 0 && t.angular.y == 0 && t.angular.z == 0;
        const std::int64_t stamp = transport::to_ns(sample.data.header.stamp);
        if (stamp < sent) continue;  // published before the e-stop
        if (zero && std::isnan(s.estop_stop_latency_ms)) s.estop_stop_latency_ms = static_cast<double>(sample.info.receive_timestamp_ns - sent) / 1e6;
        if (!zero) s.nonzero_after_estop = true;
      }
    }
    say(fmt::format("e-stop: zero velocity after {:.1f} ms{}", s.estop_stop_latency_ms,
                    s.nonzero_after_estop ? ", BUT a non-zero velocity followed" : ""));
    msg::OperatorCommand reset;
    reset.kind = msg::CommandKind::reset;
    send(reset, 3s);
    return s;
  }

 private:
  // The ROI the operator draws: the upright box of the target's true corners on the newest frame
  // that shows it, in that frame's pixels and with its stamp.
  std::optional<msg::CommandAck> select_roi(Clock::time_point deadline) {
    std::optional<msg::TrackState> truth;
    while (!truth && Clock::now() < deadline) {
      truth_auv_.wait(200ms);
      if (auto t = newest(truth_auv_); t && t->data.mode != msg::TrackMode::lost) truth = t->data;
    }
    if (!truth) return std::nullopt;
    float x0 = 1e9F, y0 = 1e9F, x1 = -1e9F, y1 = -1e9F;
    for (const auto& c : truth->corners) {
      x0 = std::min(x0, c.x), y0 = std::min(y0, c.y), x1 = std::max(x1, c.x), y1 = std::max(y1, c.y);
    }
    msg::OperatorCommand roi;
    roi.kind = msg::CommandKind::select_roi;
    roi.target_role = "auv";
    roi.roi.x = std::max(0.0F, x0);
    roi.roi.y = std::max(0.0F, y0);
    roi.roi.width = std::min(x1, static_cast<float>(truth->image_width) - 1) - roi.roi.x;
    roi.roi.height = std::min(y1, static_cast<float>(truth->image_height) - 1) - roi.roi.y;
    roi.roi_frame_stamp = truth->header.stamp;
    return send(roi, 10s);
  }

  void check_grasp_before_confirm(Summary& s) {
    if (newest(grasp_)) s.grasp_published_before_confirm = true;
  }

  std::uint64_t id_ = 0;
  transport::Writer<msg::OperatorCommand> commands_;
  transport::Reader<msg::CommandAck> acks_;
  transport::Reader<msg::TrackState> truth_auv_;
  transport::Reader<msg::PoseStamped> truth_hrov_;
  transport::Reader<msg::TrackState> track_;
  transport::Reader<msg::IbvsState> ibvs_;
  transport::Reader<msg::RecognitionState> recognition_;
  transport::Reader<msg::PoseStamped> grasp_;
  transport::Reader<msg::TwistStamped> velocity_;
  transport::Reader<msg::CompressedImage> preview_;
};

std::string num(double v) { return std::isfinite(v) ? fmt::format("{:.3f}", v) : "null"; }

double percentile(std::vector<double> v, double p) {
  if (v.empty()) return NAN;
  std::sort(v.begin(), v.end());
  return v[std::min(v.size() - 1, static_cast<std::size_t>(p * static_cast<double>(v.size() - 1) + 0.5))];
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"superion-demo: the engines on the simulated world, with a scripted operator"};
  int domain = -1;
  bool json = false, no_launch = false;
  double timeout_s = 90;
  std::string config = "config/sim.yaml", models = "models";
  app.add_option("-d,--domain", domain, "DDS domain id (default: SUPERION_DOMAIN_ID, else 0)")->check(CLI::Range(0, 232));
  app.add_flag("--json", json, "print the mission summary as JSON");
  app.add_option("--config", config, "engine configuration")->capture_default_str();
  app.add_option("--models-dir", models, "model library")->capture_default_str();
  app.add_option("--timeout", timeout_s, "give up after this many seconds")->check(CLI::Range(10.0, 3600.0));
  app.add_flag("--no-launch", no_launch, "do not start superion-sim and superion-engine (they already run)");
  bool headless = true;
  app.add_flag("--headless", headless, "play the scripted operator (the default: there is no console yet)");
  CLI11_PARSE(app, argc, argv);
  try {
    if (domain < 0) domain = transport::default_domain_id();
    const std::filesystem::path bin = std::filesystem::read_symlink("/proc/self/exe").parent_path();
    std::unique_ptr<Child> sim, engine;
    // The children's logs go to a folder of their own, not into the caller's working directory.
    const std::filesystem::path logs = std::filesystem::temp_directory_path() / ("superion-demo-" + std::to_string(getpid()));
    if (!no_launch) {
      std::filesystem::create_directories(logs);
      sim = std::make_unique<Child>(std::vector<std::string>{(bin / "superion-sim").string(), "-d", std::to_string(domain),
                                                             "--models-dir", models},
                                    (logs / "superion-sim.log").string());
      engine = std::make_unique<Child>(std::vector<std::string>{(bin / "superion-engine").string(), "-d",
                                                                std::to_string(domain), "-c", config},
                                       (logs / "superion-engine.log").string());
      if (!sim->started() || !engine->started()) {
        std::cerr << "superion-demo: cannot start superion-sim / superion-engine from " << bin << "\n";
        return 2;
      }
    }
    transport::Participant participant(domain, "superion-demo operator");
    if (!json) {
      std::cout << "superion demo on domain " << domain << " (" << transport::effective_dds_config().describe() << ")\n";
      if (!no_launch) std::cout << "simulator and engine logs: " << logs.string() << "\n";
    }
    Operator op(participant);
    const Summary s = op.run(timeout_s);
    if (engine) engine->stop();
    if (sim) sim->stop();
    const bool ok = s.acquired && s.ibvs_converged && s.final_rms_px < 5 && s.recognition_found &&
                    s.translation_error_mm < 20 && !s.grasp_published_before_confirm && s.grasp_published_after_confirm &&
                    s.estop_stop_latency_ms <= 100 && !s.nonzero_after_estop;
    if (json) {
      std::cout << fmt::format(
                       R"({{"acquired": {}, "time_to_acquire_s": {}, "ibvs_converged": {}, "time_to_converge_s": {}, "final_rms_px": {}, )"
                       R"("recognition_found": {}, "translation_error_mm": {}, "grasp_published_before_confirm": {}, )"
                       R"("grasp_published_after_confirm": {}, "estop_stop_latency_ms": {}, "nonzero_after_estop": {}, )"
                       R"("frame_to_command_ms": {{"median": {}, "p99": {}, "samples": {}}}, "ok": {}}})",
                       s.acquired, num(s.time_to_acquire_s), s.ibvs_converged, num(s.time_to_converge_s), num(s.final_rms_px),
                       s.recognition_found, num(s.translation_error_mm), s.grasp_published_before_confirm,
                       s.grasp_published_after_confirm, num(s.estop_stop_latency_ms), s.nonzero_after_estop,
                       num(percentile(s.frame_to_command_ms, 0.5)), num(percentile(s.frame_to_command_ms, 0.99)),
                       s.frame_to_command_ms.size(), ok)
                << std::endl;
    } else {
      for (const auto& line : s.log) std::cout << line << "\n";
      std::cout << fmt::format("frame to command: median {} ms, p99 {} ms over {} frames\n",
                               num(percentile(s.frame_to_command_ms, 0.5)), num(percentile(s.frame_to_command_ms, 0.99)),
                               s.frame_to_command_ms.size());
      std::cout << (ok ? "mission: PASS\n" : "mission: FAIL\n");
    }
    return ok ? 0 : 1;
  } catch (const std::exception& e) {
    std::cerr << "superion-demo: " << e.what() << "\n";
    return 2;
  }
}
