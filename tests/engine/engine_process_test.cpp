// The whole system as processes on loopback: superion-sim, superion-engine and the operator
// (this test, or superion-demo). Domains 80..89.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <signal.h>

#include <unistd.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>
#include <thread>

#include "child_process.h"
#include "superion/transport/participant.h"
#include "superion/transport/reader.h"
#include "superion/transport/stamps.h"
#include "superion/transport/topics.h"
#include "superion/transport/writer.h"

namespace superion {
namespace {

using namespace std::chrono_literals;
using ::testing::HasSubstr;
using testing::ChildProcess;

std::string bin(const char* name) { return std::string{SUPERION_BIN_DIR} + "/" + name; }
std::string src(const char* path) { return std::string{SUPERION_SOURCE_DIR} + "/" + path; }

std::unique_ptr<ChildProcess> start_sim(int domain) {
  return std::make_unique<ChildProcess>(
      std::vector<std::string>{bin("superion-sim"), "-d", std::to_string(domain), "--models-dir", src("models")});
}
std::unique_ptr<ChildProcess> start_engine(int domain) {
  return std::make_unique<ChildProcess>(
      std::vector<std::string>{bin("superion-engine"), "-d", std::to_string(domain), "-c", src("config/sim.yaml")});
}

// A minimal operator: sends commands and collects their acknowledgements.
class TestOperator {
 public:
  explicit TestOperator(transport::Participant& p)
      : commands_(p, transport::topics::kOperatorCommand, transport::Qos::command()),
        acks_(p, transport::topics::kCommandAck, transport::topics::ack_qos()) {}

  std::optional<msg::CommandAck> send(msg::OperatorCommand c, std::uint64_t id) {
    c.command_id = id;
    if (c.issuer.empty()) c.issuer = "engine-test";
    EXPECT_TRUE(commands_.wait_for_readers(1, 30s));
    EXPECT_TRUE(commands_.write(c));
    const auto deadline = std::chrono::steady_clock::now() + 15s;
    std::vector<transport::Sample<msg::CommandAck>> batch;
    while (std::chrono::steady_clock::now() < deadline) {
      if (!acks_.wait(100ms)) continue;
      batch.clear();
      acks_.take(batch);
      for (const auto& a : batch) {
        if (a.data.command_id == id && a.data.issuer == c.issuer) return a.data;
      }
    }
    return std::nullopt;
  }
  transport::Writer<msg::OperatorCommand>& writer() { return commands_; }

 private:
  transport::Writer<msg::OperatorCommand> commands_;
  transport::Reader<msg::CommandAck> acks_;
};

template <class T>
std::optional<T> wait_for(transport::Reader<T>& r, std::chrono::milliseconds timeout,
                          const std::function<bool(const T&)>& ok = [](const T&) { return true; }) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  std::vector<transport::Sample<T>> batch;
  while (std::chrono::steady_clock::now() < deadline) {
    if (!r.wait(100ms)) continue;
    batch.clear();
    r.take(batch);
    for (auto it = batch.rbegin(); it != batch.rend(); ++it) {
      if (ok(it->data)) return it->data;
    }
  }
  return std::nullopt;
}

// The operator draws the ROI as the upright box of the simulator's true corners, until the engine
// accepts one (it may not have the frame yet). The truth it was drawn on, or nullopt; `ack` holds
// the last answer.
std::optional<msg::TrackState> select_roi_from_truth(TestOperator& op, transport::Reader<msg::TrackState>& truth,
                                                     std::optional<msg::CommandAck>& ack) {
  for (std::uint64_t id = 1; id < 20; ++id) {
    const auto t = wait_for<msg::TrackState>(truth, 10s, [](const msg::TrackState& s) { return s.mode != msg::TrackMode::lost; });
    if (!t) return std::nullopt;
    float x0 = 1e9F, y0 = 1e9F, x1 = -1e9F, y1 = -1e9F;
    for (const auto& c : t->corners) x0 = std::min(x0, c.x), y0 = std::min(y0, c.y), x1 = std::max(x1, c.x), y1 = std::max(y1, c.y);
    msg::OperatorCommand roi;
    roi.kind = msg::CommandKind::select_roi;
    roi.roi = {x0, y0, x1 - x0, y1 - y0};
    roi.roi_frame_stamp = t->header.stamp;
    ack = op.send(roi, id);
    if (ack && ack->accepted) return t;
  }
  return std::nullopt;
}

TEST(EngineSystem, TheHeadlessDemoMissionSucceeds) {
  ChildProcess demo({bin("superion-demo"), "-d", "80", "--json", "--config", src("config/sim.yaml"), "--models-dir",
                     src("models"), "--timeout", "150"});
  const auto line = demo.wait_for_line("\"ok\"", 200s);
  ASSERT_TRUE(line) << demo.output();
  EXPECT_THAT(*line, HasSubstr("\"grasp_published_before_confirm\": false"));
  EXPECT_THAT(*line, HasSubstr("\"ok\": true")) << *line;
  EXPECT_EQ(demo.wait_exit(30s), 0);
}

TEST(EngineSystem, BadCommandsAreRejectedWithAReasonAndTheEngineGoesOn) {
  constexpr int kDomain = 81;
  auto sim = start_sim(kDomain);
  auto engine = start_engine(kDomain);
  transport::Participant p(kDomain, "engine_process_test");
  TestOperator op(p);
  transport::Reader<msg::Heartbeat> heartbeat(p, transport::topics::kHeartbeat, transport::Qos::state());
  ASSERT_TRUE(wait_for(heartbeat, 30s)) << "no heartbeat from the engine";

  msg::OperatorCommand engage;
  engage.kind = msg::CommandKind::engage_servo;
  auto a = op.send(engage, 1);
  ASSERT_TRUE(a);
  EXPECT_FALSE(a->accepted);
  EXPECT_THAT(a->reason, HasSubstr("no target"));

  msg::OperatorCommand roi;
  roi.kind = msg::CommandKind::select_roi;
  roi.roi = {600, 400, 200, 200};  // past the 640x480 image
  a = op.send(roi, 2);
  for (int i = 3; a && a->reason.find("no camera frame") != std::string::npos && i < 40; ++i) {
    std::this_thread::sleep_for(500ms);
    a = op.send(roi, static_cast<std::uint64_t>(i));
  }
  ASSERT_TRUE(a);
  EXPECT_FALSE(a->accepted);
  EXPECT_THAT(a->reason, HasSubstr("outside the 640x480 image"));

  msg::OperatorCommand model;
  model.kind = msg::CommandKind::select_model;
  model.model_id = "submarine";
  a = op.send(model, 100);
  ASSERT_TRUE(a);
  EXPECT_FALSE(a->accepted);
  EXPECT_THAT(a->reason, HasSubstr("unknown model 'submarine'"));
  EXPECT_THAT(a->reason, HasSubstr("amphora"));

  msg::OperatorCommand confirm;
  confirm.kind = msg::CommandKind::confirm_grasp;
  confirm.pose_seq = 999999;
  a = op.send(confirm, 101);
  ASSERT_TRUE(a);
  EXPECT_FALSE(a->accepted);

  // The same command again is answered again, never applied twice.
  a = op.send(model, 100);
  ASSERT_TRUE(a);
  EXPECT_THAT(a->reason, HasSubstr("duplicate"));

  // A malformed command (no issuer) gets no ack; the engine reports it and keeps beating.
  msg::OperatorCommand anonymous;
  anonymous.kind = msg::CommandKind::estop;
  anonymous.issuer = "";
  anonymous.command_id = 7;
  ASSERT_TRUE(op.writer().write(anonymous));
  const auto hb = wait_for<msg::Heartbeat>(heartbeat, 10s, [](const msg::Heartbeat& h) {
    return h.last_error.find("malformed operator command") != std::string::npos;
  });
  ASSERT_TRUE(hb) << "the engine did not report the malformed command";
  EXPECT_THAT(hb->last_error, HasSubstr("no issuer"));
  for (const auto& pl : hb->pipelines) {
    if (pl.name == "estop_latched") FAIL() << "a malformed e-stop must not be applied";
  }
}

TEST(EngineSystem, KillingTheEngineMidServoStopsTheVehicle) {
  constexpr int kDomain = 82;
  auto sim = start_sim(kDomain);
  auto engine = start_engine(kDomain);
  transport::Participant p(kDomain, "engine_process_test");
  TestOperator op(p);
  transport::Reader<msg::TrackState> truth(p, "rt/superion/sim/auv_target", transport::Qos::sensor(2));
  transport::Reader<msg::VehicleNavigation> nav(p, transport::topics::kAuvNavigation, transport::Qos::sensor(4));
  transport::Reader<msg::CompressedImage> preview(p, transport::topics::kAuvPreview, transport::Qos::sensor(1));
  ASSERT_TRUE(wait_for(preview, 60s)) << "the engine shows no camera";

  std::optional<msg::CommandAck> a;
  ASSERT_TRUE(select_roi_from_truth(op, truth, a)) << (a ? a->reason : "no answer");
  msg::OperatorCommand engage;
  engage.kind = msg::CommandKind::engage_servo;
  ASSERT_TRUE(op.send(engage, 100));

  const auto speed = [](const msg::VehicleNavigation& n) {
    const auto& v = n.velocity;
    return std::sqrt(v.linear.x * v.linear.x + v.linear.y * v.linear.y + v.linear.z * v.linear.z) + std::abs(v.angular.z);
  };
  const auto moving = wait_for<msg::VehicleNavigation>(nav, 20s, [&](const msg::VehicleNavigation& n) { return speed(n) > 0.03; });
  ASSERT_TRUE(moving) << "the vehicle never moved under servoing";
  kill(engine->pid(), SIGKILL);
  const double at_kill = speed(*moving);
  // The vehicle refuses commands older than 0.5 s and decays with its ~1 s time constants.
  std::this_thread::sleep_for(4s);
  const auto after = wait_for(nav, 5s);
  ASSERT_TRUE(after);
  EXPECT_LT(speed(*after), std::max(0.01, 0.1 * at_kill)) << "still moving 4 s after the engine died";
}

// The target's turn in the image: the angle of its top edge (TL to TR), degrees.
double image_turn_deg(const msg::TrackState& s) {
  return std::atan2(s.corners[1].y - s.corners[0].y, s.corners[1].x - s.corners[0].x) * 180.0 / M_PI;
}

struct Turns {
  double truth_deg = 0.0;                // the target's, from the simulator's truth
  std::optional<double> tracked_deg;    // the tracked corners' (the ROI drawn upright: 0 at the start)
};

// The simulated AUV turned by a steady yaw disturbance of 2 deg/s while it servos on the target,
// the engine tracking with our KCF's rotation filter on or off. The target's turn in the image
// 25 s after servoing engaged, relative to its turn when the ROI was drawn; nullopt when the target
// left the view.
std::optional<Turns> turn_after_servoing(int domain, bool rotation) {
  // config/sim.yaml with the rotation filter set and the model library named absolutely.
  std::ifstream in(src("config/sim.yaml"));
  std::stringstream text;
  text << in.rdbuf();
  std::string yaml = text.str();
  // Its dat: section turns the filter on with every turn taken (small_turn_deg: 0); off, that key
  // has to go too (it needs the filter).
  const std::size_t on = yaml.find("    rotation: true");
  const std::size_t small = yaml.find("    small_turn_deg: 0");
  if (on == std::string::npos || small == std::string::npos || small < on) {
    ADD_FAILURE() << "config/sim.yaml's dat: section has no 'rotation: true' followed by 'small_turn_deg: 0'";
    return std::nullopt;
  }
  if (!rotation) {
    yaml.erase(small, yaml.find('\n', small) + 1 - small);
    yaml.replace(on, 18, "    rotation: false");
  }
  yaml.replace(yaml.find("../models"), 9, src("models"));
  const std::filesystem::path config = std::filesystem::temp_directory_path() /
                                       ("superion-rotation-" + std::to_string(getpid()) + "-" + std::to_string(domain) + ".yaml");
  std::ofstream(config) << yaml;
  auto sim = std::make_unique<ChildProcess>(std::vector<std::string>{bin("superion-sim"), "-d", std::to_string(domain), "--no-hrov",
                                                                     "--yaw-drift", "2"});
  auto engine = std::make_unique<ChildProcess>(
      std::vector<std::string>{bin("superion-engine"), "-d", std::to_string(domain), "-c", config.string()});
  transport::Participant p(domain, "engine_process_test");
  TestOperator op(p);
  transport::Reader<msg::TrackState> truth(p, "rt/superion/sim/auv_target", transport::Qos::sensor(2));
  transport::Reader<msg::CompressedImage> preview(p, transport::topics::kAuvPreview, transport::Qos::sensor(1));
  transport::Reader<msg::TrackState> tracked(p, transport::topics::kAuvTrackState, transport::Qos::state());
  const auto cleanup = [&] { std::filesystem::remove(config); };
  if (!wait_for(preview, 60s)) {
    cleanup();
    ADD_FAILURE() << "the engine shows no camera";
    return std::nullopt;
  }
  std::optional<msg::CommandAck> a;
  const std::optional<msg::TrackState> drawn_on = select_roi_from_truth(op, truth, a);
  cleanup();
  if (!drawn_on) {
    ADD_FAILURE() << "ROI refused: " << (a ? a->reason : "no answer");
    return std::nullopt;
  }
  const double start_turn = image_turn_deg(*drawn_on);
  msg::OperatorCommand engage;
  engage.kind = msg::CommandKind::engage_servo;
  const auto engaged = op.send(engage, 100);
  if (!(engaged && engaged->accepted)) {
    ADD_FAILURE() << "engage refused: " << (engaged ? engaged->reason : "no answer");
    return std::nullopt;
  }
  std::this_thread::sleep_for(25s);
  const auto end = wait_for(truth, 5s);
  const auto seen = wait_for<msg::TrackState>(tracked, 5s, [](const msg::TrackState& s) { return s.mode != msg::TrackMode::lost; });
  if (!end || end->mode == msg::TrackMode::lost) return std::nullopt;
  Turns turns{std::remainder(image_turn_deg(*end) - start_turn, 360.0), std::nullopt};
  if (seen) turns.tracked_deg = image_turn_deg(*seen);
  return turns;
}

TEST(EngineSystem, WithTheRotationFilterTheServoHoldsTheHeadingAgainstAYawDisturbance) {
  // With it, the tracked corners turn with the target and the servo's yaw (with its integral)
  // cancels the disturbance.
  const std::optional<Turns> held = turn_after_servoing(84, true);
  ASSERT_TRUE(held) << "the target left the view";
  // (-0.5 to -1.9 degrees in five runs, the tracked corners 0.4 to 1.7 degrees behind.)
  EXPECT_LT(std::abs(held->truth_deg), 5.0);
  ASSERT_TRUE(held->tracked_deg) << "no tracked frame at the end";
  EXPECT_NEAR(*held->tracked_deg, held->truth_deg, 3.0);  // the corners turn as the target does
  // Without it, the tracked box stays upright whatever the target does: the yaw error is zero and
  // the disturbance turns the vehicle on (50 degrees in 25 s, less what detections catch).
  const std::optional<Turns> drifted = turn_after_servoing(85, false);
  std::cout << "target's turn after 25 s: " << held->truth_deg << " deg (tracked " << *held->tracked_deg
            << ") with the rotation filter, "
            << (drifted ? std::to_string(drifted->truth_deg) + " deg" : std::string("out of view")) << " without\n";
  if (drifted) {
    EXPECT_GT(std::abs(drifted->truth_deg), 15.0);
  }
}

TEST(EngineSystem, TheSimulatedVehicleFollowsACola2BodyVelocityRequest) {
  constexpr int kDomain = 83;
  auto sim = std::make_unique<ChildProcess>(std::vector<std::string>{bin("superion-sim"), "-d", std::to_string(kDomain), "--no-hrov"});
  transport::Participant p(kDomain, "engine_process_test");
  transport::Writer<msg::BodyVelocityReq> requests(p, transport::topics::kAuvBodyVelocityRequest, transport::Qos::sensor(4));
  transport::Reader<msg::VehicleNavigation> nav(p, transport::topics::kAuvNavigation, transport::Qos::sensor(4));
  ASSERT_TRUE(requests.wait_for_readers(1, 30s)) << "the simulator does not read body velocity requests";
  const auto send_for = [&](double surge, bool surge_disabled, std::chrono::milliseconds how_long) {
    const auto until = std::chrono::steady_clock::now() + how_long;
    while (std::chrono::steady_clock::now() < until) {
      msg::BodyVelocityReq r;
      r.header = {transport::to_time_msg(transport::now_ns()), "base_link"};
      r.goal = {"engine_process_test", 10};
      r.twist.linear.x = surge;
      r.disable_axis.x = surge_disabled;
      r.disable_axis.roll = r.disable_axis.pitch = true;
      EXPECT_TRUE(requests.write(r));
      std::this_thread::sleep_for(50ms);
    }
  };
  send_for(0.3, false, 3s);
  const auto moving = wait_for<msg::VehicleNavigation>(nav, 2s, [](const msg::VehicleNavigation& n) { return n.velocity.linear.x > 0.1; });
  EXPECT_TRUE(moving) << "the vehicle did not surge on a body velocity request";
  send_for(0.3, true, 4s);  // the same request with surge disabled: the vehicle stops
  const auto stopped = wait_for(nav, 2s);
  ASSERT_TRUE(stopped);
  EXPECT_LT(stopped->velocity.linear.x, 0.05);
}

}  // namespace
}  // namespace superion
