// fault_probe: what the fault-injection tests need to see on the vehicle's side of the link,
// printed as JSON lines for the test to read: the simulated vehicle's speed (its navigation) and
// the target's true box in the camera (the simulator's ground truth, for choosing an ROI).
//   fault_probe DOMAIN SECONDS
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "superion/transport/participant.h"
#include "superion/transport/reader.h"
#include "superion/transport/topics.h"

int main(int argc, char** argv) {
  using namespace superion;
  if (argc != 3) {
    std::fprintf(stderr, "usage: fault_probe DOMAIN SECONDS\n");
    return 2;
  }
  const int domain = std::atoi(argv[1]);
  const double seconds = std::atof(argv[2]);
  transport::Participant p(domain, "fault_probe");
  transport::Reader<msg::VehicleNavigation> nav(p, transport::topics::kAuvNavigation, transport::Qos::sensor(8));
  transport::Reader<msg::TrackState> truth(p, "rt/superion/sim/auv_target", transport::Qos::sensor(2));
  transport::WaitSet waits(p);
  waits.attach(nav);
  waits.attach(truth);
  const auto start = std::chrono::steady_clock::now();
  const auto end = start + std::chrono::duration<double>(seconds);
  auto next_truth = start;
  std::vector<transport::Sample<msg::VehicleNavigation>> navs;
  std::vector<transport::Sample<msg::TrackState>> truths;
  std::printf("{\"event\":\"probe_ready\"}\n");
  std::fflush(stdout);
  while (std::chrono::steady_clock::now() < end) {
    waits.wait(std::chrono::milliseconds(200));
    const auto now = std::chrono::steady_clock::now();
    const double t_ms = std::chrono::duration<double, std::milli>(now - start).count();
    navs.clear();
    nav.take(navs);
    for (const auto& n : navs) {
      const auto& v = n.data.velocity;
      const double speed = std::sqrt(v.linear.x * v.linear.x + v.linear.y * v.linear.y + v.linear.z * v.linear.z) +
                           std::abs(v.angular.z);
      std::printf("{\"event\":\"nav\",\"t_ms\":%.1f,\"speed\":%.5f}\n", t_ms, speed);
    }
    truths.clear();
    truth.take(truths);
    if (!truths.empty() && now >= next_truth && truths.back().data.mode != msg::TrackMode::lost) {
      float x0 = 1e9F, y0 = 1e9F, x1 = -1e9F, y1 = -1e9F;
      for (const auto& c : truths.back().data.corners) {
        x0 = std::min(x0, c.x), y0 = std::min(y0, c.y), x1 = std::max(x1, c.x), y1 = std::max(y1, c.y);
      }
      std::printf("{\"event\":\"target\",\"t_ms\":%.1f,\"roi\":\"%.0f %.0f %.0f %.0f\"}\n", t_ms, x0, y0, x1 - x0, y1 - y0);
      next_truth = now + std::chrono::milliseconds(500);
    }
    std::fflush(stdout);
  }
  return 0;
}
