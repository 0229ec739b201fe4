// bench-engine-latency: camera frame -> velocity command of the AUV engine, on the bus, in
// tracking mode. Starts superion-sim (AUV only) and superion-engine (AUV role, the tracker asked
// for) on a loopback domain of its own, draws the target's ROI from the simulator's truth,
// engages servoing and, for --duration seconds, measures for every frame the engine tracked
// (TrackState mode "track") the IbvsState of that frame (header stamp = the camera stamp; the
// engine writes it right after the velocity command of the frame): its DDS source timestamp (the
// engine's clock at the write) minus the camera stamp (set by the simulator right after
// rendering, before conversion and write) is frame -> command published; its arrival here minus
// the camera stamp adds the delivery to a subscriber. All processes share this machine's clock.
// Prints one JSON object.
#include <CLI/CLI.hpp>
#include <fcntl.h>
#include <fmt/format.h>
#include <fmt/ranges.h>
#include <sched.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <optional>
#include <stop_token>
#include <thread>
#include <vector>

#include "superion/common/logged_child.h"
#include "superion/transport/participant.h"
#include "superion/transport/reader.h"
#include "superion/transport/stamps.h"
#include "superion/transport/topics.h"
#include "superion/transport/writer.h"

extern char** environ;

namespace {

using namespace superion;
using namespace std::chrono_literals;
using Clock = std::chrono::steady_clock;

using Child = LoggedChild;

struct Stats {
  double median = NAN, p90 = NAN, p99 = NAN, max = NAN;
  std::size_t samples = 0;
};

Stats stats_of(std::vector<double> v) {
  Stats s;
  s.samples = v.size();
  if (v.empty()) return s;
  std::sort(v.begin(), v.end());
  const auto at = [&](double p) { return v[std::min(v.size() - 1, static_cast<std::size_t>(std::ceil(p * static_cast<double>(v.size())) - 1))]; };
  s.median = at(0.5), s.p90 = at(0.9), s.p99 = at(0.99), s.max = v.back();
  return s;
}

std::string json(const Stats& s) {
  const auto n = [](double v) { return std::isfinite(v) ? fmt::format("{:.2f}", v) : std::string{"null"}; };
  return fmt::format(R"({{"median": {}, "p90": {}, "p99": {}, "max": {}, "samples": {}}})", n(s.median), n(s.p90), n(s.p99),
                     n(s.max), s.samples);
}

// The machine's own speed during the run: on this shared virtual machine the same binary's
// tracker step took 1.4x longer at one hour than at another, the machine quiet both times
// (docs/vision.md). A fixed computation over 2 MB (a frame's worth of memory, as a tracker step
// touches; about 1 ms, 1 % of a core) once per frame, timed: its median, p99 and max say how fast
// the machine was while the latency was measured. It runs half a frame period after the newest
// frame's command came in (`last_frame_ns`), between frames: a probe on its own 100 ms clock
// drifts onto the frames' arrival and delays them (the first frames after the engage, where it
// starts, were 5-12 ms late, docs/engine.md "Latency").
std::vector<double> probe_machine(const std::stop_token& stop, const std::atomic<std::int64_t>& last_frame_ns,
                                  std::chrono::nanoseconds frame_period) {
  std::vector<double> ms;
  std::vector<float> v(std::size_t{1} << 19, 1.0F);  // touched here, before the first frame is measured
  volatile float sink = 0;
  std::int64_t probed_after = 0;
  while (!stop.stop_requested()) {
    const std::int64_t frame = last_frame_ns.load();
    if (frame == 0 || frame == probed_after) {  // no new frame yet: look again soon
      std::this_thread::sleep_for(5ms);
      continue;
    }
    probed_after = frame;
    const std::int64_t at = frame + frame_period.count() / 2;
    for (std::int64_t left = at - transport::now_ns(); left > 0 && !stop.stop_requested(); left = at - transport::now_ns()) {
      std::this_thread::sleep_for(std::chrono::nanoseconds(std::min<std::int64_t>(left, 5'000'000)));  // stop within 5 ms
    }
    const auto t0 = Clock::now();
    float s = 0;
    for (int pass = 0; pass < 3; ++pass) {
      for (float& x : v) x = x * 0.9999F + 0.5F, s += x;
    }
    sink = sink + s;
    ms.push_back(std::chrono::duration<double, std::milli>(Clock::now() - t0).count());
  }
  return ms;
}

template <class T>
std::vector<transport::Sample<T>> take_all(transport::Reader<T>& r) {
  std::vector<transport::Sample<T>> batch;
  r.take(batch, 256);
  return batch;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"bench-engine-latency: AUV engine camera frame -> velocity command latency, on loopback"};
  int domain = 109;
  std::string tracker = "kcf", engine_bin, sim_bin;
  int redetect_interval = 150;  // DAT's default: a periodic re-detection every 150 frames
  double duration_s = 30, camera_rate = 10;
  int realtime_priority = 0;
  bool lock_memory = false;
  app.add_option("-d,--domain", domain, "DDS domain id")->capture_default_str()->check(CLI::Range(0, 232));
  app.add_option("--tracker", tracker, "DAT tracker (a name of vision::tracker_names())")->capture_default_str();
  app.add_option("--redetect-interval", redetect_interval,
                 "DAT's redetect_interval_frames (0: no periodic re-detection, whose SIFT runs on the frame's path)")
      ->capture_default_str()
      ->check(CLI::Range(0, 100000));
  app.add_option("--duration", duration_s, "seconds of servoing measured")->capture_default_str()->check(CLI::Range(5.0, 600.0));
  app.add_option("--camera-rate", camera_rate, "simulated camera frames per second")->capture_default_str()->check(CLI::Range(1.0, 60.0));
  app.add_option("--realtime-priority", realtime_priority, "the engine's engine.realtime_priority (SCHED_FIFO; 0: off)")
      ->capture_default_str()->check(CLI::Range(0, 99));
  app.add_flag("--lock-memory", lock_memory, "the engine's engine.lock_memory (mlockall, malloc keeping freed memory)");
  app.add_option("--engine", engine_bin, "superion-engine to measure (default: next to this program)");
  app.add_option("--sim", sim_bin, "superion-sim (default: next to this program)");
  double settle_s = 2.0;
  app.add_option("--settle", settle_s,
                 "seconds the camera stream runs before the ROI is drawn (an operator takes seconds; the stream's first "
                 "frames carry the transport's and the engine's start-up)")
      ->capture_default_str()
      ->check(CLI::Range(0.0, 60.0));
  std::vector<int> cpus;
  app.add_option("--cpus", cpus,
                 "CPUs the simulator, the engine and this benchmark run on (comma-separated ids; default: anywhere). "
                 "The camera's driver and the engine on one core: no frame handed across virtual CPUs")
      ->delimiter(',')
      ->check(CLI::Range(0, 1023));
  std::string frames_csv;
  app.add_option("--frames-csv", frames_csv,
                 "also write every measured frame (stamp_ns, frame_to_command_ms, dat_ms, outside_dat_ms) to this CSV file");
  CLI11_PARSE(app, argc, argv);
  try {
    const std::filesystem::path bin = std::filesystem::read_symlink("/proc/self/exe").parent_path();
    if (engine_bin.empty()) engine_bin = (bin / "superion-engine").string();
    if (sim_bin.empty()) sim_bin = (bin / "superion-sim").string();
    const auto work = std::filesystem::temp_directory_path() / fmt::format("superion-bench-latency-{}", getpid());
    std::filesystem::create_directories(work);
    // The simulation configuration (config/sim.yaml) with the AUV role only and the tracker asked for.
    const auto config = work / "engine.yaml";
    std::ofstream(config) << fmt::format(
        "engine: {{name: bench-engine, roles: [auv]{}{}}}\n"
        "auv:\n  camera: {{source: dds, topic: rt/superion/auv/camera/image}}\n"
        "  preview: {{rate_hz: 5, width_px: 320, jpeg_quality: 70}}\n"
        "  dat: {{tracker: {}, phog_loss_threshold: 0.8, working_scale: 1.0, redetect_interval_frames: {}}}\n"
        "  ibvs: {{desired: {{size: fraction_of_width, width_fraction: 0.2}}}}\n",
        realtime_priority > 0 ? fmt::format(", realtime_priority: {}", realtime_priority) : std::string{},
        lock_memory ? ", lock_memory: true" : "", tracker,
        redetect_interval);
    if (!cpus.empty()) {  // before the children start: they inherit the set
      cpu_set_t set;
      CPU_ZERO(&set);
      for (const int cpu : cpus) CPU_SET(cpu, &set);
      if (sched_setaffinity(0, sizeof set, &set) != 0) {
        throw std::runtime_error(fmt::format("--cpus {}: {}", fmt::join(cpus, ","), std::strerror(errno)));
      }
    }
    Child sim({sim_bin, "-d", std::to_string(domain), "--no-hrov", "--camera-rate", fmt::format("{}", camera_rate)},
              (work / "sim.log").string());
    Child engine({engine_bin, "-d", std::to_string(domain), "-c", config.string()}, (work / "engine.log").string());
    if (!sim.started() || !engine.started()) throw std::runtime_error("cannot start " + sim_bin + " or " + engine_bin);

    transport::Participant p(domain, "bench-engine-latency");
    transport::Writer<msg::OperatorCommand> commands(p, transport::topics::kOperatorCommand, transport::Qos::command());
    transport::Reader<msg::CommandAck> acks(p, transport::topics::kCommandAck, transport::topics::ack_qos());
    transport::Reader<msg::TrackState> truth(p, "rt/superion/sim/auv_target", transport::Qos::sensor(2));
    transport::Reader<msg::TrackState> track(p, transport::topics::kAuvTrackState, transport::Qos::state(64));
    transport::Reader<msg::IbvsState> ibvs(p, transport::topics::kAuvIbvsState, transport::Qos::state(64));
    std::uint64_t id = 0;
    const auto send = [&](msg::OperatorCommand c) -> std::optional<msg::CommandAck> {
      c.command_id = ++id;
      c.issuer = "bench-engine-latency";
      c.header.stamp = transport::to_time_msg(transport::now_ns());
      if (!commands.write(c)) return std::nullopt;
      const auto deadline = Clock::now() + 10s;
      while (Clock::now() < deadline) {
        if (!acks.wait(50ms)) continue;
        for (const auto& a : take_all(acks)) {
          if (a.data.command_id == c.command_id && a.data.issuer == c.issuer) return a.data;
        }
      }
      return std::nullopt;
    };
    if (!commands.wait_for_readers(1, 30s)) throw std::runtime_error("the engine did not start (see " + work.string() + ")");

    // The stream runs --settle seconds first (from the first truth frame on).
    {
      const auto first_frame_deadline = Clock::now() + 30s;
      while (take_all(truth).empty() && Clock::now() < first_frame_deadline) truth.wait(200ms);
      std::this_thread::sleep_for(std::chrono::duration<double>(settle_s));
    }
    // The operator draws the ROI: the upright box of the true corners, on that frame.
    std::optional<msg::CommandAck> ack;
    for (int attempt = 0; attempt < 40 && !(ack && ack->accepted); ++attempt) {
      std::optional<msg::TrackState> t;
      while (!t) {
        truth.wait(200ms);
        for (const auto& s : take_all(truth)) {
          if (s.data.mode != msg::TrackMode::lost) t = s.data;
        }
      }
      float x0 = 1e9F, y0 = 1e9F, x1 = -1e9F, y1 = -1e9F;
      for (const auto& c : t->corners) x0 = std::min(x0, c.x), y0 = std::min(y0, c.y), x1 = std::max(x1, c.x), y1 = std::max(y1, c.y);
      msg::OperatorCommand roi;
      roi.kind = msg::CommandKind::select_roi;
      roi.roi = {std::max(0.0F, x0), std::max(0.0F, y0), x1 - std::max(0.0F, x0), y1 - std::max(0.0F, y0)};
      roi.roi_frame_stamp = t->header.stamp;
      ack = send(roi);
      if (!(ack && ack->accepted)) std::this_thread::sleep_for(300ms);
    }
    if (!(ack && ack->accepted)) throw std::runtime_error("the ROI was not accepted: " + (ack ? ack->reason : std::string{"no answer"}));
    msg::OperatorCommand engage;
    engage.kind = msg::CommandKind::engage_servo;
    // Measured: the frames rendered from the engage on. Those before it were tracked while
    // servoing was off, and the ROI's own frame gets its state from the watchdog's step after
    // the ROI command (tens of ms after its stamp, not a frame -> command path).
    const std::int64_t engage_sent_ns = transport::now_ns();
    if (auto a = send(engage); !(a && a->accepted)) throw std::runtime_error("servoing not engaged");

    std::map<std::int64_t, msg::TrackMode> modes;     // frame stamp -> DAT mode
    std::map<std::int64_t, float> dat_ms;             // frame stamp -> DAT processing time
    std::map<std::int64_t, std::pair<std::int64_t, std::int64_t>> command_at;  // frame stamp -> first IbvsState (written, received)
    std::size_t ticks = 0;
    std::vector<double> probe_ms;
    std::atomic<std::int64_t> last_frame_ns{0};  // receipt of the newest frame's IbvsState, for the probe's phase
    const auto frame_period = std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::duration<double>(1.0 / camera_rate));
    std::jthread probe([&](const std::stop_token& stop) { probe_ms = probe_machine(stop, last_frame_ns, frame_period); });  // joined on any exit
    const auto until = Clock::now() + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(duration_s));
    while (Clock::now() < until) {
      ibvs.wait(100ms);
      for (const auto& s : take_all(track)) {
        modes[transport::to_ns(s.data.header.stamp)] = s.data.mode;
        dat_ms[transport::to_ns(s.data.header.stamp)] = s.data.processing_time_ms;
      }
      for (const auto& s : take_all(ibvs)) {
        const std::int64_t stamp = transport::to_ns(s.data.header.stamp);
        // The source timestamp is the engine's clock when it wrote the state, right after the
        // velocity command of that frame: frame -> command published. The receive time adds the
        // delivery to this process.
        if (!command_at.emplace(stamp, std::make_pair(s.info.source_timestamp_ns, s.info.receive_timestamp_ns)).second) {
          ++ticks;
        } else {
          last_frame_ns = s.info.receive_timestamp_ns;
        }
      }
    }
    probe.request_stop();
    probe.join();
    for (const auto& s : take_all(track)) {
      modes[transport::to_ns(s.data.header.stamp)] = s.data.mode;
      dat_ms[transport::to_ns(s.data.header.stamp)] = s.data.processing_time_ms;
    }
    std::vector<double> latency_ms, received_ms, dat, outside_dat;
    std::ofstream csv;
    if (!frames_csv.empty()) {
      csv.open(frames_csv);
      if (!csv) throw std::runtime_error("cannot write " + frames_csv);
      csv << "stamp_ns,frame_to_command_ms,dat_ms,outside_dat_ms\n";
    }
    std::size_t frames = 0, tracked = 0;
    std::size_t before_engage = 0;
    for (const auto& [stamp, mode] : modes) {
      if (stamp < engage_sent_ns) {
        ++before_engage;
        continue;
      }
      ++frames;
      if (mode != msg::TrackMode::track) continue;
      ++tracked;
      dat.push_back(dat_ms[stamp]);
      if (const auto it = command_at.find(stamp); it != command_at.end()) {
        latency_ms.push_back(static_cast<double>(it->second.first - stamp) / 1e6);
        received_ms.push_back(static_cast<double>(it->second.second - stamp) / 1e6);
        // The rest of the path: the frame's transfer and copy, the IBVS step, the writes.
        outside_dat.push_back(latency_ms.back() - dat.back());
        if (csv.is_open()) csv << fmt::format("{},{:.3f},{:.3f},{:.3f}\n", stamp, latency_ms.back(), dat.back(), outside_dat.back());
      }
    }
    std::cout << fmt::format(
                     R"({{"tracker": "{}", "redetect_interval_frames": {}, "realtime_priority": {}, "lock_memory": {}, "cpus": "{}", "camera_rate_hz": {}, "settle_s": {}, "image": "640x480", "frames": {}, "tracked_frames": {}, )"
                     R"("tracked_frames_with_command": {}, "frame_to_command_ms": {}, "frame_to_command_received_ms": {}, "dat_processing_ms": {}, )"
                     R"("outside_dat_ms": {}, "repeat_steps": {}, "frames_before_engage_not_measured": {}, "machine_probe_ms": {}}})",
                     tracker, redetect_interval, realtime_priority, lock_memory, cpus.empty() ? std::string{"any"} : fmt::format("{}", fmt::join(cpus, ",")),
                     camera_rate, settle_s, frames, tracked, latency_ms.size(), json(stats_of(latency_ms)),
                     json(stats_of(received_ms)), json(stats_of(dat)), json(stats_of(outside_dat)), ticks, before_engage, json(stats_of(probe_ms)))
              << std::endl;
    std::filesystem::remove_all(work);  // kept on an error: the children's logs are in it
    return latency_ms.empty() ? 1 : 0;
  } catch (const std::exception& e) {
    std::cerr << "bench-engine-latency: " << e.what() << "\n";
    return 2;
  }
}
