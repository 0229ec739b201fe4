// Floods at the engine (on loopback, domain 125): all-NaN clouds, oversize and malformed images,
// and 10,000 operator commands a second, all at once for a bounded time. The engine's memory
// stays bounded, it keeps beating, and a real command right after the flood is answered.
#include <gtest/gtest.h>
#include <signal.h>

#include <chrono>
#include <cmath>
#include <cstring>
#include <fstream>
#include <limits>
#include <memory>
#include <string>
#include <thread>

#include "child_process.h"
#include "superion/transport/participant.h"
#include "superion/transport/reader.h"
#include "superion/transport/topics.h"
#include "superion/transport/writer.h"

namespace superion {
namespace {

using namespace std::chrono_literals;
using testing::ChildProcess;
namespace topics = transport::topics;
using transport::Qos;

std::string bin(const char* name) { return std::string{SUPERION_BIN_DIR} + "/" + name; }
std::string src(const char* path) { return std::string{SUPERION_SOURCE_DIR} + "/" + path; }

// Resident memory of a process, MiB (0 when it is gone).
double rss_mib(pid_t pid) {
  std::ifstream f("/proc/" + std::to_string(pid) + "/status");
  for (std::string line; std::getline(f, line);) {
    if (line.rfind("VmRSS:", 0) == 0) return std::stod(line.substr(6)) / 1024.0;
  }
  return 0;
}

msg::PointCloud2 nan_cloud(std::uint32_t width, std::uint32_t height) {
  msg::PointCloud2 c;
  c.width = width;
  c.height = height;
  c.fields = {{"x", 0, msg::PointField::kFloat32, 1}, {"y", 4, msg::PointField::kFloat32, 1},
              {"z", 8, msg::PointField::kFloat32, 1}};
  c.point_step = 12;
  c.row_step = 12 * width;
  c.is_dense = false;
  c.data.resize(static_cast<std::size_t>(c.row_step) * height);
  const float nan = std::numeric_limits<float>::quiet_NaN();
  for (std::size_t i = 0; i + 4 <= c.data.size(); i += 4) std::memcpy(&c.data[i], &nan, 4);
  return c;
}

TEST(Flood, TheEngineStaysBoundedAndResponsiveUnderFloodsOfBadInputAndCommands) {
  constexpr int kDomain = 125;
  signal(SIGPIPE, SIG_IGN);
  ChildProcess engine({bin("superion-engine"), "-d", std::to_string(kDomain), "-c", src("config/sim.yaml")});
  transport::Participant p(kDomain, "flood_test");
  transport::Writer<msg::OperatorCommand> commands(p, topics::kOperatorCommand, Qos::command());
  transport::Writer<msg::PointCloud2> clouds(p, topics::kHrovCloud, Qos::sensor(2));
  transport::Writer<msg::Image> images(p, topics::kAuvImage, Qos::sensor(2));
  transport::Reader<msg::Heartbeat> heartbeat(p, topics::kHeartbeat, Qos::state(8));
  transport::Reader<msg::CommandAck> acks(p, topics::kCommandAck, topics::ack_qos());
  ASSERT_TRUE(heartbeat.wait_for_writers(1, 60s)) << "no engine";
  ASSERT_TRUE(commands.wait_for_readers(1, 60s));
  std::this_thread::sleep_for(2s);  // the engine settles (models loaded)
  const double rss_before = rss_mib(engine.pid());
  ASSERT_GT(rss_before, 0);

  // The flood: 20,000 commands at 10,000 a second (every one distinct; 2 s), a 640x480 all-NaN
  // cloud at 30 Hz, and images that are too big or inconsistent at 10 Hz. Bounded by count and by
  // time (30 s). Under AddressSanitizer (test and engine instrumented, every call several times
  // slower) the flood is 5,000 commands at the rate the instrumented writer reaches: there the
  // test is about memory safety under the flood; the rate and the answer time are the normal
  // build's.
#if defined(__SANITIZE_ADDRESS__)
  constexpr std::uint64_t kFloodCommands = 5000;
#else
  constexpr std::uint64_t kFloodCommands = 20000;
#endif
  const auto start = std::chrono::steady_clock::now();
  const auto end = start + 30s;
  const msg::PointCloud2 cloud = nan_cloud(640, 480);
  msg::Image oversize;  // 8000 x 4000 rgb8: 96 MB, past the 64 MiB limit
  oversize.width = 8000;
  oversize.height = 4000;
  oversize.encoding = "rgb8";
  oversize.step = 3 * 8000;
  oversize.data.resize(64);  // and the data does not even match the header
  msg::Image lying = oversize;  // a plausible header with a short buffer
  lying.width = 640;
  lying.height = 480;
  lying.step = 1920;
  std::uint64_t id = 1;
  std::uint64_t sent = 0;
  double rss_peak = rss_before;
  int beats_during = 0;
  auto next_cloud = start, next_image = start, next_sample = start;
  std::vector<transport::Sample<msg::Heartbeat>> beats;
  std::vector<transport::Sample<msg::CommandAck>> taken;
  for (auto now = start; now < end && sent < kFloodCommands; now = std::chrono::steady_clock::now()) {
    // 100 commands per 10 ms slot: 10,000 a second.
    for (int i = 0; i < 100; ++i) {
      msg::OperatorCommand c;
      c.issuer = "flood";
      c.command_id = id++;
      c.kind = msg::CommandKind::disengage_servo;
      if (commands.write(c)) ++sent;
    }
    if (now >= next_cloud) {
      clouds.write(cloud);
      next_cloud += 33ms;
    }
    if (now >= next_image) {
      images.write(id % 2 == 0 ? oversize : lying);
      next_image += 100ms;
    }
    if (now >= next_sample) {
      rss_peak = std::max(rss_peak, rss_mib(engine.pid()));
      next_sample += 100ms;
      beats.clear();
      beats_during += static_cast<int>(heartbeat.take(beats));
      taken.clear();
      while (acks.take(taken, 1024) > 0) taken.clear();  // keep our own reader from growing
    }
    std::this_thread::sleep_until(now + 10ms);
  }
  EXPECT_GE(sent, kFloodCommands) << "the flood itself was too slow to mean anything";

  // Responsive: a real command right after the flood is answered within 5 s.
  msg::OperatorCommand estop;
  estop.issuer = "flood-check";
  estop.command_id = 1;
  estop.kind = msg::CommandKind::estop;
  ASSERT_TRUE(commands.write(estop));
  bool answered = false;
  const auto flood_end = std::chrono::steady_clock::now();
  for (const auto until = std::chrono::steady_clock::now() + 60s; !answered && std::chrono::steady_clock::now() < until;) {
    if (!acks.wait(100ms)) continue;
    taken.clear();
    acks.take(taken, 1024);
    for (const auto& a : taken) answered = answered || (a.data.issuer == "flood-check" && a.data.accepted);
  }
  const double answer_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - flood_end).count();
  EXPECT_TRUE(answered) << "the engine did not answer an e-stop right after the flood";
  EXPECT_LT(answer_ms, 5000.0);
  RecordProperty("estop_answer_ms", std::to_string(answer_ms));
  // Still beating, and it said what it rejected.
  std::this_thread::sleep_for(2s);
  beats.clear();
  heartbeat.take(beats);
  ASSERT_FALSE(beats.empty()) << "no heartbeat after the flood";
  EXPECT_GE(beats_during + static_cast<int>(beats.size()), 3);
  const double rss_after = rss_mib(engine.pid());
  EXPECT_GT(rss_after, 0) << "the engine died";
  // Under AddressSanitizer (the whole build is instrumented, the engine too) freed memory is held
  // in ASan's quarantine, up to its quarantine_size_mb (256 MiB by default) before it is reused:
  // that much more resident memory is ASan's by design, not the engine's.
#if defined(__SANITIZE_ADDRESS__)
  constexpr double kSanitizerHeldMiB = 256.0;
#else
  constexpr double kSanitizerHeldMiB = 0.0;
#endif
  EXPECT_LT(rss_peak - rss_before, 512.0 + kSanitizerHeldMiB) << "memory grew by " << rss_peak - rss_before << " MiB during the flood";
  EXPECT_LT(rss_after - rss_before, 256.0 + kSanitizerHeldMiB) << "memory kept " << rss_after - rss_before << " MiB after the flood";
  RecordProperty("rss_before_mib", std::to_string(rss_before));
  RecordProperty("rss_peak_mib", std::to_string(rss_peak));
  RecordProperty("commands_sent", std::to_string(sent));
}

}  // namespace
}  // namespace superion
