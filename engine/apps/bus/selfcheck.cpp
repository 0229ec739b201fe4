#include "selfcheck.h"

#include <fmt/format.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstring>
#include <iostream>
#include <thread>
#include <vector>

#include "superion/transport/image_conversions.h"
#include "superion/transport/participant.h"
#include "superion/transport/reader.h"
#include "superion/transport/stamps.h"
#include "superion/transport/writer.h"

extern char** environ;

namespace superion::bus {
namespace {

using Clock = std::chrono::steady_clock;

// Reliable is checked as "every frame arrives": keep-all on both sides, so that a slow reader (an
// instrumented build, a loaded machine) holds back the writer instead of losing the oldest frames
// of a keep-last cache it has not taken yet (which reliable keep-last allows).
transport::Qos stream_qos(const StreamOptions& o) {
  if (!o.reliable) return transport::Qos::sensor(o.depth);
  transport::Qos q = transport::Qos::reliable_stream(o.depth);
  q.history = transport::Qos::History::keep_all;
  q.max_blocking_time = std::chrono::seconds(5);
  return q;
}

std::int64_t wall_ns() { return transport::now_ns(); }

// Frame seq: every row r holds the byte (seq + r) & 0xff; the first 8 bytes hold seq itself.
void fill_frame(cv::Mat& frame, std::uint64_t seq) {
  for (int r = 0; r < frame.rows; ++r) {
    std::memset(frame.ptr(r), static_cast<int>((seq + r) & 0xFF), frame.cols * frame.elemSize());
  }
  std::memcpy(frame.data, &seq, sizeof seq);
}

bool frame_intact(const cv::Mat& frame, std::uint64_t* seq_out) {
  std::uint64_t seq = 0;
  std::memcpy(&seq, frame.data, sizeof seq);
  *seq_out = seq;
  const std::size_t row_bytes = frame.cols * frame.elemSize();
  for (int r = 0; r < frame.rows; ++r) {
    const auto expected = static_cast<std::uint8_t>((seq + r) & 0xFF);
    const std::uint8_t* p = frame.ptr(r);
    const std::size_t from = r == 0 ? sizeof seq : 0;
    for (std::size_t i = from; i < row_bytes; ++i) {
      if (p[i] != expected) return false;
    }
  }
  return true;
}

double percentile(std::vector<double> v, double p) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  const auto i = static_cast<std::size_t>(p * static_cast<double>(v.size() - 1) + 0.5);
  return v[std::min(i, v.size() - 1)];
}

// A tiny reader of the publisher's one-line JSON report: the value of an integer key.
long json_int(const std::string& text, const std::string& key) {
  const auto at = text.find("\"" + key + "\":");
  if (at == std::string::npos) return -1;
  return std::strtol(text.c_str() + at + key.size() + 3, nullptr, 10);
}

}  // namespace

namespace {

// An organised cloud in the compact x, y, z, rgb (FLOAT32 x 4) layout; seq in the first 8 bytes.
msg::PointCloud2 make_cloud(int width, int height) {
  msg::PointCloud2 c;
  c.header.frame_id = "stereo";
  c.width = static_cast<std::uint32_t>(width);
  c.height = static_cast<std::uint32_t>(height);
  c.fields = {{"x", 0, msg::PointField::kFloat32, 1}, {"y", 4, msg::PointField::kFloat32, 1},
              {"z", 8, msg::PointField::kFloat32, 1}, {"rgb", 12, msg::PointField::kFloat32, 1}};
  c.point_step = 16;
  c.row_step = c.width * c.point_step;
  c.data.resize(std::size_t{c.row_step} * c.height);
  for (std::size_t i = 0; i < c.data.size() / 4; ++i) {
    const float v = static_cast<float>(i % 1000) * 0.001F;
    std::memcpy(c.data.data() + 4 * i, &v, 4);
  }
  return c;
}

msg::Header stamped(const char* frame, std::int64_t now) { return {transport::to_time_msg(now), frame}; }

// Publishes frames at the rate for the duration: make(seq, now) builds each sample.
template <class T, class Make>
int stream(const StreamOptions& o, Make make) {
  transport::Participant participant(o.domain_id, "superion-bus stream-publish");
  transport::Writer<T> writer(participant, o.topic, stream_qos(o));
  if (!writer.wait_for_readers(1, std::chrono::seconds(15))) {
    std::cout << R"({"error": "no subscriber matched within 15 s", "sent": 0})" << std::endl;
    return 1;
  }
  const auto period = std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(1.0 / o.rate_hz));
  const auto frames = static_cast<std::uint64_t>(o.duration_s * o.rate_hz);
  std::uint64_t sent = 0, failed = 0, bytes = 0;
  auto next = Clock::now();
  for (std::uint64_t seq = 0; seq < frames; ++seq) {
    std::this_thread::sleep_until(next);
    next += period;
    const std::int64_t now = wall_ns();
    const T* sample = make(seq, now);
    if (sample != nullptr && writer.write(*sample, now)) {
      ++sent;
      bytes += sample->data.size();
    } else {
      ++failed;
    }
  }
  const bool acked = writer.wait_for_acks(std::chrono::seconds(10));
  std::cout << fmt::format(R"({{"sent": {}, "failed": {}, "acked": {}, "payload_bytes": {}}})", sent, failed,
                           acked ? 1 : 0, bytes)
            << std::endl;
  return 0;
}

}  // namespace

int run_stream_publisher(const StreamOptions& o) {
  if (o.cloud) {
    msg::PointCloud2 cloud = make_cloud(o.width, o.height);
    return stream<msg::PointCloud2>(o, [&](std::uint64_t seq, std::int64_t now) {
      cloud.header = stamped("stereo", now);
      std::memcpy(cloud.data.data(), &seq, sizeof seq);
      return &cloud;
    });
  }
  cv::Mat frame(o.height, o.width, CV_8UC3);
  Result<msg::Image> image = Result<msg::Image>::error("no frame yet");
  return stream<msg::Image>(o, [&](std::uint64_t seq, std::int64_t now) -> const msg::Image* {
    fill_frame(frame, seq);
    image = transport::to_image_msg(frame, stamped("camera", now));
    return image ? &image.value() : nullptr;
  });
}

int run_selfcheck(const StreamOptions& o, const std::string& self_exe) {
  transport::Participant participant(o.domain_id, "superion-bus selfcheck");
  transport::Reader<msg::Image> reader(participant, o.topic, stream_qos(o));

  int out_pipe[2];
  if (pipe(out_pipe) != 0) {
    std::cerr << "selfcheck: pipe failed: " << std::strerror(errno) << "\n";
    return 2;
  }
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, out_pipe[1], STDOUT_FILENO);
  posix_spawn_file_actions_addclose(&actions, out_pipe[0]);
  const std::vector<std::string> args = {
      self_exe, "--domain", std::to_string(o.domain_id), "stream-publish",
      "--duration", fmt::format("{}", o.duration_s), "--rate", fmt::format("{}", o.rate_hz),
      "--width", std::to_string(o.width), "--height", std::to_string(o.height),
      "--qos", o.reliable ? "reliable" : "best-effort", "--depth", std::to_string(o.depth), "--topic", o.topic};
  std::vector<char*> argv;
  for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  pid_t child = 0;
  const int spawn_rc = posix_spawn(&child, self_exe.c_str(), &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  close(out_pipe[1]);
  if (spawn_rc != 0) {
    std::cerr << "selfcheck: cannot start the publisher " << self_exe << ": " << std::strerror(spawn_rc) << "\n";
    return 2;
  }
  if (!o.json) {
    std::cout << fmt::format("selfcheck: publisher pid {} streams {}x{} bgr8 at {} Hz for {} s ({} QoS), domain {}\n",
                             child, o.width, o.height, o.rate_hz, o.duration_s,
                             o.reliable ? "reliable" : "best-effort", o.domain_id)
              << std::flush;
  }

  std::vector<double> latency_ms;
  std::uint64_t received = 0, corrupt = 0, out_of_order = 0, bytes = 0;
  std::int64_t last_seq = -1;
  std::vector<transport::Sample<msg::Image>> batch;
  int status = 0;
  bool child_done = false;
  auto drain_until = Clock::time_point::max();
  const auto give_up = Clock::now() + std::chrono::duration<double>(o.duration_s + 40.0);
  while (Clock::now() < drain_until && Clock::now() < give_up) {
    if (reader.wait(std::chrono::milliseconds(100))) {
      batch.clear();
      reader.take(batch);
      for (auto& s : batch) {
        ++received;
        bytes += s.data.data.size();
        latency_ms.push_back(static_cast<double>(s.info.receive_timestamp_ns - s.info.source_timestamp_ns) / 1e6);
        auto mat = transport::from_image_msg(s.data);
        std::uint64_t seq = 0;
        if (!mat || !frame_intact(mat.value(), &seq)) {
          ++corrupt;
          continue;
        }
        if (static_cast<std::int64_t>(seq) <= last_seq) ++out_of_order;
        last_seq = static_cast<std::int64_t>(seq);
      }
    }
    if (!child_done && waitpid(child, &status, WNOHANG) == child) {
      child_done = true;
      drain_until = Clock::now() + std::chrono::milliseconds(500);
    }
  }
  if (!child_done) {
    kill(child, SIGTERM);
    waitpid(child, &status, 0);
  }
  std::string report;
  char buf[4096];
  ssize_t n = 0;
  while ((n = read(out_pipe[0], buf, sizeof buf)) > 0) report.append(buf, static_cast<std::size_t>(n));
  close(out_pipe[0]);

  const long sent = json_int(report, "sent");
  const double delivered = sent > 0 ? static_cast<double>(received) / static_cast<double>(sent) : 0.0;
  const double mbps = static_cast<double>(bytes) / 1e6 / o.duration_s;
  const bool ok = sent > 0 && corrupt == 0 && out_of_order == 0 &&
                  (o.reliable ? received == static_cast<std::uint64_t>(sent) : received > 0) &&
                  reader.rejected_count() == 0;
  if (o.json) {
    std::cout << fmt::format(
        R"({{"benchmark": "bus_image_stream", "width": {}, "height": {}, "encoding": "bgr8", "rate_hz": {}, )"
        R"("duration_s": {}, "qos": "{}", "sent": {}, "received": {}, "delivered_ratio": {:.4f}, "corrupt": {}, )"
        R"("out_of_order": {}, "rejected": {}, "latency_ms": {{"median": {:.3f}, "p99": {:.3f}, "max": {:.3f}}}, )"
        R"("throughput_MBps": {:.1f}, "ok": {}}})",
        o.width, o.height, o.rate_hz, o.duration_s, o.reliable ? "reliable" : "best-effort", sent,
        received, delivered, corrupt, out_of_order, reader.rejected_count(), percentile(latency_ms, 0.5),
        percentile(latency_ms, 0.99), percentile(latency_ms, 1.0), mbps, ok ? "true" : "false")
              << std::endl;
  } else {
    std::cout << fmt::format(
        "selfcheck: sent {} received {} (delivered {:.1f}%), corrupt {}, out of order {}, rejected {}\n"
        "selfcheck: latency median {:.2f} ms, p99 {:.2f} ms, max {:.2f} ms; {:.1f} MB/s\n"
        "selfcheck: {}\n",
        sent, received, 100.0 * delivered, corrupt, out_of_order, reader.rejected_count(),
        percentile(latency_ms, 0.5), percentile(latency_ms, 0.99), percentile(latency_ms, 1.0), mbps,
        ok ? "PASS" : "FAIL (publisher said: " + report + ")");
  }
  return ok ? 0 : 1;
}

}  // namespace superion::bus
