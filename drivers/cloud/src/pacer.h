#pragma once
// Private: paces a source at a rate (sleeps until the next item is due; never bursts to catch up).
#include <chrono>
#include <cstdint>
#include <thread>

namespace superion::drivers {

inline std::int64_t wall_now_ns() {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::system_clock::now().time_since_epoch()).count();
}

class Pacer {
 public:
  using Clock = std::chrono::steady_clock;
  explicit Pacer(double rate_hz)
      : period_(rate_hz > 0 ? std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(1.0 / rate_hz))
                            : Clock::duration::zero()) {}
  void wait() {
    if (period_ == Clock::duration::zero()) return;
    const auto now = Clock::now();
    if (next_ < now - period_) next_ = now;
    std::this_thread::sleep_until(next_);
    next_ += period_;
  }

 private:
  Clock::duration period_;
  Clock::time_point next_ = Clock::now();
};

}  // namespace superion::drivers
