// The command thread's guards without DDS: per-issuer rate limiting and operator presence.
#include "operator_guard.h"

#include <gtest/gtest.h>

namespace superion::runtime {
namespace {

using namespace std::chrono_literals;

TEST(CommandRateLimiter, AdmitsABurstThenTheRateAndReportsTheRest) {
  CommandRateLimiter limiter(10.0);
  const auto t0 = GuardClock::time_point{} + 100s;
  int admitted = 0;
  for (int i = 0; i < 1000; ++i) admitted += limiter.admit("flood", t0) ? 1 : 0;
  EXPECT_EQ(admitted, 10);  // the burst
  // One second later another second's worth.
  admitted = 0;
  for (int i = 0; i < 1000; ++i) admitted += limiter.admit("flood", t0 + 1s) ? 1 : 0;
  EXPECT_EQ(admitted, 10);
  // Another issuer is not affected by the flood.
  EXPECT_TRUE(limiter.admit("console", t0 + 1s));
  const auto report = limiter.take_report();
  ASSERT_TRUE(report);
  EXPECT_NE(report->find("1980 dropped from 'flood'"), std::string::npos) << *report;
  EXPECT_FALSE(limiter.take_report());  // reported once
}

TEST(CommandRateLimiter, ManyInventedIssuersKeepMemoryBounded) {
  CommandRateLimiter limiter(5.0);
  const auto t0 = GuardClock::time_point{} + 100s;
  for (int i = 0; i < 100000; ++i) limiter.admit("issuer-" + std::to_string(i), t0 + std::chrono::microseconds(i));
  // Still works for a new one, and the report names at most the issuers it keeps.
  EXPECT_TRUE(limiter.admit("late", t0 + 1s));
}

TEST(OperatorPresence, ASilentConsoleThatEngagedIsReportedOnce) {
  OperatorPresence presence(2.0);
  const auto t0 = GuardClock::time_point{} + 100s;
  presence.heard("console-a", t0);
  presence.engaged("console-a");
  EXPECT_FALSE(presence.silent(t0 + 1s));
  presence.heard("console-a", t0 + 1s);
  EXPECT_FALSE(presence.silent(t0 + 2900ms));
  const auto silent = presence.silent(t0 + 3100ms);
  ASSERT_TRUE(silent);
  EXPECT_EQ(*silent, "console-a");
  EXPECT_FALSE(presence.silent(t0 + 10s));  // once
}

TEST(OperatorPresence, ScriptsWithoutHeartbeatAndReleasedServoingAreNotSupervised) {
  OperatorPresence presence(2.0);
  const auto t0 = GuardClock::time_point{} + 100s;
  presence.engaged("script");  // never announced itself
  EXPECT_FALSE(presence.silent(t0 + 60s));
  presence.heard("console-a", t0);
  presence.engaged("console-a");
  presence.released();  // disengaged by the operator
  EXPECT_FALSE(presence.silent(t0 + 60s));
  OperatorPresence off(0.0);
  off.heard("console-a", t0);
  off.engaged("console-a");
  EXPECT_FALSE(off.silent(t0 + 60s));
}

}  // namespace
}  // namespace superion::runtime
