// Fault injection across two hosts: the vehicle (superion-sim + superion-engine) and the operator
// (superion-console --batch, superion-record) in separate network namespaces joined by a veth
// pair that the test makes (netns_pair.h); DDS runs only on that pair. Domains 120..129.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <signal.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <memory>
#include <regex>
#include <string>
#include <thread>

#include "child_process.h"
#include "netns_pair.h"
#include "superion/bag/bag_reader.h"

namespace superion {
namespace {

using namespace std::chrono_literals;
using testing::ChildProcess;
using testing::NetnsPair;
namespace fs = std::filesystem;

std::string bin(const char* name) { return std::string{SUPERION_BIN_DIR} + "/" + name; }
std::string src(const char* path) { return std::string{SUPERION_SOURCE_DIR} + "/" + path; }

double number_after(const std::string& line, const std::string& key) {
  const auto at = line.find("\"" + key + "\":");
  if (at == std::string::npos) return std::nan("");
  return std::strtod(line.c_str() + at + key.size() + 3, nullptr);
}

class FaultInjection : public ::testing::Test {
 protected:
  void SetUp() override {
    signal(SIGPIPE, SIG_IGN);  // a killed child's stdin must not kill the test
    static int count = 0;
    const int id = getpid() % 40 * 6 + count++ % 6;
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    const std::string test = info != nullptr ? info->name() : "";
    NetnsPair::Impairment impairment{0.2, 200, bin("link_emulator")};
    const bool impaired = test.find("Impaired") != std::string::npos;
    net_ = std::make_unique<NetnsPair>(std::to_string(getpid() % 100000) + "x" + std::to_string(count), id,
                                       impaired ? &impairment : nullptr);
    if (!net_->available()) GTEST_SKIP() << net_->why_not();
  }

  void start_vehicle(int domain) {
    const std::string d = std::to_string(domain);
    sim_ = std::make_unique<ChildProcess>(
        net_->on(NetnsPair::vehicle, {bin("superion-sim"), "-d", d, "--models-dir", src("models")}));
    engine_ = start_engine(domain);
    probe_ = std::make_unique<ChildProcess>(net_->on(NetnsPair::vehicle, {bin("fault_probe"), d, "170"}));
  }
  std::unique_ptr<ChildProcess> start_engine(int domain) const {
    return std::make_unique<ChildProcess>(net_->on(
        NetnsPair::vehicle, {bin("superion-engine"), "-d", std::to_string(domain), "-c", src("config/sim.yaml")}));
  }
  std::unique_ptr<ChildProcess> start_console(int domain) const {
    return std::make_unique<ChildProcess>(
        net_->on(NetnsPair::op, {bin("superion-console"), "--batch", "-d", std::to_string(domain), "--status-hz", "5",
                                 "--issuer", "fault-console"}),
        true);
  }

  // Draws the ROI on the true target (retrying while the engine has no frame yet), engages, and
  // waits until the vehicle moves. Returns the speed seen.
  double acquire_and_engage(ChildProcess& console) {
    bool accepted = false;
    for (int attempt = 0; attempt < 20 && !accepted; ++attempt) {
      const auto target = probe_->wait_for_line("\"target\"", 20s);
      if (!target) break;
      std::smatch m;
      if (!std::regex_search(*target, m, std::regex("\"roi\":\"([^\"]+)\""))) continue;
      console.write_stdin("roi " + m[1].str() + "\n");
      for (const auto until = std::chrono::steady_clock::now() + 10s; std::chrono::steady_clock::now() < until;) {
        const auto log = console.wait_for_line("\"event\":\"log\"", 2s);
        if (!log || log->find(" roi ") == std::string::npos) continue;
        if (log->find(": accepted by") != std::string::npos) accepted = true;
        if (accepted || log->find("REFUSED") != std::string::npos) break;
      }
    }
    if (!accepted) return -1;
    console.write_stdin("engage\n");
    for (const auto deadline = std::chrono::steady_clock::now() + 30s; std::chrono::steady_clock::now() < deadline;) {
      const auto line = probe_->wait_for_line("\"nav\"", 5s);
      if (!line) break;
      const double speed = number_after(*line, "speed");
      if (speed > 0.03) return speed;
    }
    return 0;
  }

  // The vehicle's speed after `settle`: the newest navigation sample then.
  double speed_after(std::chrono::milliseconds settle) {
    const auto until = std::chrono::steady_clock::now() + settle;
    double speed = std::nan("");
    while (std::chrono::steady_clock::now() < until) {
      const auto line = probe_->wait_for_line("\"nav\"", 2s);
      if (line) speed = number_after(*line, "speed");
    }
    return speed;
  }

  std::unique_ptr<NetnsPair> net_;
  std::unique_ptr<ChildProcess> sim_, engine_, probe_;
};

TEST_F(FaultInjection, EngineKilledMidServoStopsTheVehicleWithinItsCommandTimeout) {
  start_vehicle(120);
  auto console = start_console(120);
  const double moving = acquire_and_engage(*console);
  ASSERT_GT(moving, 0.03) << "servoing never moved the vehicle\n" << console->output();
  kill(engine_->pid(), SIGKILL);
  // The vehicle drops commands older than 0.5 s, then slows with its ~1 s time constants.
  const double after = speed_after(4s);
  EXPECT_LT(after, std::max(0.01, 0.1 * moving)) << "still moving 4 s after the engine died";
  // The console sees the engine's link go.
  EXPECT_TRUE(console->wait_for_line("\"auv_link\":\"lost\"", 10s)) << console->output();
}

TEST_F(FaultInjection, ARestartedConsoleHasTheWholePictureWithinTwoSeconds) {
  start_vehicle(121);
  auto console = start_console(121);
  ASSERT_GT(acquire_and_engage(*console), 0.03) << console->output();
  // "complete" is printed once; it may have gone by while the ROI's answer was awaited.
  ASSERT_TRUE(console->has_read("\"event\":\"complete\"") || console->wait_for_line("\"event\":\"complete\"", 10s))
      << console->output();
  kill(console->pid(), SIGKILL);
  console->wait_exit(5s);
  auto again = start_console(121);
  const auto complete = again->wait_for_line("\"event\":\"complete\"", 10s);
  ASSERT_TRUE(complete) << again->output();
  const double t_ms = number_after(*complete, "t_ms");
  EXPECT_LT(t_ms, 2000.0) << "the restarted console took " << t_ms << " ms for the full state";
  // And it is the live state: still tracking and engaged.
  const auto status = again->wait_for_line("\"event\":\"status\"", 5s);
  ASSERT_TRUE(status);
  EXPECT_THAT(*status, ::testing::HasSubstr("\"engaged\":true"));
  EXPECT_THAT(*status, ::testing::HasSubstr("\"mode\":\"track\""));
}

TEST_F(FaultInjection, ARecorderKilledOnTheOtherHostLeavesABagMissingAtMostTheLastSecond) {
  start_vehicle(122);
  const fs::path bag = fs::temp_directory_path() / ("superion-fault-bag-" + std::to_string(getpid()));
  fs::remove_all(bag);
  auto recorder = std::make_unique<ChildProcess>(
      net_->on(NetnsPair::op, {bin("superion-record"), "-d", "122", "-o", bag.string(), "-q"}));
  ASSERT_TRUE(probe_->wait_for_line("\"nav\"", 60s)) << "the vehicle never came up";
  std::this_thread::sleep_for(5s);
  const auto killed_at =
      std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::system_clock::now().time_since_epoch()).count();
  kill(recorder->pid(), SIGKILL);
  recorder->wait_exit(5s);
  auto reader = bag::BagReader::open(bag);
  ASSERT_TRUE(reader) << reader.error();
  const auto& s = reader.value()->summary();
  EXPECT_GT(s.message_count, 20U);
  EXPECT_GE(s.starting_time_ns + s.duration_ns, killed_at - 1'000'000'000) << "more than the last second was lost";
  fs::remove_all(bag);
}

TEST_F(FaultInjection, ACutLinkStopsTheVehicleAndTheConsoleRecoversWhenItReturns) {
  start_vehicle(123);
  auto console = start_console(123);
  ASSERT_GT(acquire_and_engage(*console), 0.03) << console->output();
  ASSERT_TRUE(net_->set_link(false));
  // The engine loses the operator's heartbeats and disengages; the console sees the link go.
  EXPECT_TRUE(console->wait_for_line("\"auv_link\":\"lost\"", 10s)) << console->output();
  const double after = speed_after(8s);
  EXPECT_LT(after, 0.01) << "the vehicle still moves with the operator's link cut";
  ASSERT_TRUE(net_->set_link(true));
  const auto back = console->wait_for_line("\"auv_link\":\"up\"", 15s);
  EXPECT_TRUE(back) << console->output();
  const auto status = console->wait_for_line("\"engaged\":false", 10s);
  EXPECT_TRUE(status) << "servoing must stay disengaged after the link returns, until the operator engages";
}

// 20 % of the packets lost and 200 ms of delay each way: every command is answered or reported
// unanswered, and none is answered (applied) twice.
TEST_F(FaultInjection, OnAnImpairedLinkEveryCommandIsAnsweredOnceOrReportedUnanswered) {
  start_vehicle(124);
  auto console = start_console(124);
  ASSERT_TRUE(console->wait_for_line("\"auv_link\":\"up\"", 60s)) << "no engine across the link\n" << console->output();
  constexpr int kCommands = 10;
  for (int i = 0; i < kCommands; ++i) {
    console->write_stdin(i % 2 == 0 ? "model toolbox\n" : "model amphora\n");
    std::this_thread::sleep_for(300ms);
  }
  // By command tag (#N): the answers (accepted / REFUSED, a late one logged as "?") and the
  // "no answer" reports. Every command gets one of them; none is answered twice.
  std::map<std::string, int> answers, unanswered;
  std::regex tag("\"text\":\"(#[0-9]+) (model [a-z_]+|[?]): (accepted by|REFUSED by|no answer)");
  std::regex sent_tag("\"text\":\"(#[0-9]+) model [a-z_]+ sent\"");
  std::map<std::string, double> sent_at;
  double fastest_ms = 1e9;  // quickest command -> answer: at least the 2 x 200 ms of the link
  int duplicates = 0;
  const auto outcomes = [&] {
    int n = 0;
    for (int i = 1; i <= kCommands; ++i) {
      const std::string id = "#" + std::to_string(i);
      n += (answers.count(id) + unanswered.count(id)) > 0 ? 1 : 0;
    }
    return n;
  };
  // Until every command has an outcome, then 3 s more for any second answer.
  auto until = std::chrono::steady_clock::now() + 40s;
  bool all = false;
  while (std::chrono::steady_clock::now() < until) {
    if (!all && outcomes() == kCommands) {
      all = true;
      until = std::chrono::steady_clock::now() + 3s;
    }
    const auto line = console->wait_for_line("\"event\":\"log\"", 2s);
    if (!line) continue;
    std::smatch m;
    if (std::regex_search(*line, m, sent_tag)) sent_at[m[1].str()] = number_after(*line, "t_ms");
    if (!std::regex_search(*line, m, tag)) continue;
    if (m[3].str() == "no answer") ++unanswered[m[1].str()];
    else ++answers[m[1].str()];
    if (sent_at.count(m[1].str()) > 0)
      fastest_ms = std::min(fastest_ms, number_after(*line, "t_ms") - sent_at[m[1].str()]);
    if (line->find("duplicate") != std::string::npos) ++duplicates;
  }
  EXPECT_EQ(outcomes(), kCommands) << console->output();
  for (const auto& [id, n] : answers) EXPECT_EQ(n, 1) << id << " was answered " << n << " times";
  EXPECT_EQ(duplicates, 0);
  EXPECT_GE(static_cast<int>(answers.size()), kCommands / 2) << "reliable DDS should get most commands through";
  EXPECT_GE(fastest_ms, 380.0) << "the link is not delaying: the impairment is not in place";
  RecordProperty("fastest_answer_ms", std::to_string(fastest_ms));
  RecordProperty("answered", std::to_string(answers.size()));
  RecordProperty("unanswered", std::to_string(unanswered.size()));
}

}  // namespace
}  // namespace superion
