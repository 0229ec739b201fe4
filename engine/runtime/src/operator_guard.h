#pragma once
// Two guards of the command thread, kept apart from DDS so that they are tested alone:
// - CommandRateLimiter: a token bucket per issuer, so that a flood of commands (a script gone
//   wrong, a rogue participant) cannot starve the engine or an e-stop behind it;
// - OperatorPresence: the console that engaged servoing is supervised through its own heartbeat;
//   when it falls silent (link cut, console crash) servoing is disengaged.
#include <chrono>
#include <cstdint>
#include <map>
#include <optional>
#include <string>

namespace superion::runtime {

using GuardClock = std::chrono::steady_clock;

class CommandRateLimiter {
 public:
  // per_s commands a second per issuer, with a burst of as many.
  explicit CommandRateLimiter(double per_s) : rate_(per_s) {}

  // true: apply the command; false: dropped (counted for the next report).
  bool admit(const std::string& issuer, GuardClock::time_point now);

  // "command flood: 1234 dropped from 'x'" when commands were dropped since the last call.
  std::optional<std::string> take_report();

 private:
  struct Bucket {
    double tokens = 0;
    GuardClock::time_point last{};
    std::uint64_t dropped = 0;
  };
  static constexpr std::size_t kMaxIssuers = 256;  // bounded memory whatever the issuers
  double rate_;
  std::map<std::string, Bucket> buckets_;
};

class OperatorPresence {
 public:
  // timeout_s 0: never supervises.
  explicit OperatorPresence(double timeout_s) : timeout_(std::chrono::duration<double>(timeout_s)) {}

  // A console's heartbeat (process = its issuer name).
  void heard(const std::string& issuer, GuardClock::time_point now);
  // Servoing engaged by this issuer: from now on its silence disengages.
  void engaged(const std::string& issuer);
  // Servoing ended by a command (disengage, a new ROI): nothing to supervise.
  void released() { supervised_.reset(); }

  // The supervised issuer, once, when it has been heard before and is now silent for longer
  // than the timeout; supervision then ends. Issuers never heard (scripts) are not supervised.
  std::optional<std::string> silent(GuardClock::time_point now);

 private:
  std::chrono::duration<double> timeout_;
  std::optional<std::string> supervised_;
  std::map<std::string, GuardClock::time_point> last_heard_;
};

}  // namespace superion::runtime
