// The console's batch mode on the in-process twin: commands from a pipe, JSON lines out.
#include "superion/console/batch_session.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <sstream>
#include <thread>
#include <string>
#include <vector>

#include "superion/console/in_process_client.h"

namespace superion::console {
namespace {

struct BatchSessionTest : ::testing::Test {
  InProcessEngineClient client;
  ViewModelConfig config = [] {
    ViewModelConfig c;
    c.issuer = "batch-test";
    c.camera_width_px = 640;
    c.camera_height_px = 480;
    return c;
  }();
  std::atomic<bool> stop{false};

  // Runs a session over `script` (then end of input) and returns its output lines.
  std::vector<std::string> run(const std::string& script, BatchOptions options = {}, int* rc = nullptr) {
    int fds[2];
    EXPECT_EQ(::pipe(fds), 0);
    EXPECT_EQ(::write(fds[1], script.data(), script.size()), static_cast<ssize_t>(script.size()));
    ::close(fds[1]);
    ViewModel vm(client, config);
    std::ostringstream out;
    options.exit_at_end_of_input = true;
    const int code = run_batch(vm, client, fds[0], out, options, stop);
    ::close(fds[0]);
    if (rc != nullptr) *rc = code;
    std::vector<std::string> lines;
    std::istringstream in(out.str());
    for (std::string line; std::getline(in, line);) lines.push_back(line);
    return lines;
  }

  static bool any(const std::vector<std::string>& lines, const std::string& a, const std::string& b = "") {
    for (const auto& l : lines)
      if (l.find(a) != std::string::npos && (b.empty() || l.find(b) != std::string::npos)) return true;
    return false;
  }

  void publish_auv_states() {
    msg::Heartbeat h;
    h.process = "engine-a";
    h.role = "auv";
    client.publish(h);
    msg::TrackState t;
    t.mode = msg::TrackMode::track;
    t.box = {100, 80, 64, 48};
    t.image_width = 640;
    t.image_height = 480;
    client.publish(t);
    msg::IbvsState s;
    s.engaged = true;
    s.error_norm = 12.5F;
    client.publish(s);
    msg::TwistStamped v;
    v.twist.linear.x = 0.25;
    client.publish(v);
  }
};

TEST_F(BatchSessionTest, CommandsAreSentAndTheirAcknowledgementsReported) {
  client.set_responder(engine_like_responder("engine-a"));
  int rc = -1;
  const auto lines = run("engage\nroi 10 20 30 40\nestop\nengage\n", {}, &rc);
  EXPECT_EQ(rc, 0);
  const auto sent = client.sent();
  ASSERT_EQ(sent.size(), 4U);
  EXPECT_EQ(sent[0].kind, msg::CommandKind::engage_servo);
  EXPECT_EQ(sent[1].kind, msg::CommandKind::select_roi);
  EXPECT_FLOAT_EQ(sent[1].roi.width, 30.0F);
  EXPECT_EQ(sent[2].kind, msg::CommandKind::estop);
  // The engine-like twin refuses engage while the e-stop is latched; the session says so.
  EXPECT_TRUE(any(lines, "\"event\":\"log\"", "REFUSED by engine-a")) << lines.size();
  EXPECT_TRUE(any(lines, "\"event\":\"status\"", "\"estop\":true"));
}

TEST_F(BatchSessionTest, ABadLineIsAnErrorAndTheSessionGoesOn) {
  int rc = -1;
  const auto lines = run("roi 1 2\n# a comment\n\nfly away\nengage\n", {}, &rc);
  EXPECT_EQ(rc, 1);
  EXPECT_TRUE(any(lines, "\"event\":\"error\"", "roi"));
  EXPECT_TRUE(any(lines, "\"event\":\"error\"", "fly"));
  ASSERT_EQ(client.sent().size(), 1U);  // only the engage went out
  EXPECT_EQ(client.sent()[0].kind, msg::CommandKind::engage_servo);
}

TEST_F(BatchSessionTest, CompleteOnceEveryAuvStateHasArrived) {
  auto lines = run("");
  EXPECT_FALSE(any(lines, "\"event\":\"complete\""));
  publish_auv_states();
  lines = run("");
  EXPECT_TRUE(any(lines, "\"event\":\"complete\""));
  EXPECT_TRUE(any(lines, "\"event\":\"status\"", "\"mode\":\"track\""));
  EXPECT_TRUE(any(lines, "\"error_px\":12.5"));
  EXPECT_TRUE(any(lines, "\"auv_link\":\"up\""));
}

TEST_F(BatchSessionTest, AHeldTrackIsReportedAsHeldNotTracked) {
  publish_auv_states();
  msg::TrackState t;
  t.mode = msg::TrackMode::hold;  // the engine's box is predicted over a cover
  t.box = {103, 81, 64, 48};
  t.image_width = 640;
  t.image_height = 480;
  client.publish(t);
  const auto lines = run("");
  EXPECT_TRUE(any(lines, "\"event\":\"status\"", "\"mode\":\"hold\""));
  EXPECT_FALSE(any(lines, "\"event\":\"status\"", "\"mode\":\"track\""));
}

TEST_F(BatchSessionTest, GraspConfirmationNeedsTheSecondAnswer) {
  client.set_responder(engine_like_responder("engine-h"));
  msg::Heartbeat h;
  h.process = "engine-h";
  h.role = "hrov";
  client.publish(h);
  msg::RecognitionState r;
  r.mode = msg::RecognitionMode::tracking;
  r.model_id = "amphora";
  r.pose_seq = 7;
  client.publish(r);
  // "confirm" only arms; "no" cancels; nothing is sent until "yes".
  auto lines = run("confirm\nno\n");
  EXPECT_TRUE(client.sent().empty());
  client.publish(h);
  client.publish(r);
  BatchOptions hrov;
  hrov.expect_auv = false;
  hrov.expect_hrov = true;
  lines = run("confirm\nyes\n", hrov);
  ASSERT_EQ(client.sent().size(), 1U);
  EXPECT_EQ(client.sent()[0].kind, msg::CommandKind::confirm_grasp);
  EXPECT_EQ(client.sent()[0].pose_seq, 7U);
  EXPECT_TRUE(any(lines, "\"event\":\"complete\""));
}

TEST_F(BatchSessionTest, TheConsoleAnnouncesItselfWhileItRuns) {
  config.heartbeat_period_ms = 100;
  int fds[2];
  ASSERT_EQ(::pipe(fds), 0);
  ViewModel vm(client, config);
  std::ostringstream out;
  BatchOptions options;
  // Stops after the third heartbeat (or 10 s: then the assertion below fails).
  std::thread stopper([this] {
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(10);
    while (client.announced().size() < 3 && std::chrono::steady_clock::now() < deadline)
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    stop = true;
  });
  run_batch(vm, client, fds[0], out, options, stop);
  stopper.join();
  ::close(fds[0]);
  ::close(fds[1]);
  const auto beats = client.announced();
  ASSERT_GE(beats.size(), 3U);
  EXPECT_EQ(beats.front().role, "console");
  EXPECT_EQ(beats.front().process, "batch-test");
  EXPECT_LT(beats.front().seq, beats.back().seq);
}

TEST_F(BatchSessionTest, OptionsAreValidated) {
  BatchOptions bad;
  bad.status_hz = -1;
  EXPECT_THROW(bad.validate(), std::invalid_argument);
}

}  // namespace
}  // namespace superion::console
