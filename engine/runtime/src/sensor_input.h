#pragma once
// Private: a pipeline's input from a driver instead of the bus. A producer thread reads the source
// (camera, image folder, PCD/PLY folder, stereo pair, bag) and hands the newest item to the
// pipeline through a one-slot mailbox, waking the pipeline's waitset: the pipeline thread never
// blocks on a device. Paced sources overwrite an item the pipeline has not taken (only the newest
// matters to a control loop); a bag at rate 0 waits until the pipeline took it, so an offline
// re-run processes every message. Failures are values: each is reported (heartbeat last_error,
// throttled), a corrupt item is skipped, a device that is gone is reopened every retry_s, the end
// of a finite source is reported once. The watchdog zeroes the velocity while nothing comes.
#include <condition_variable>
#include <functional>
#include <mutex>
#include <optional>
#include <thread>

#include "engine_context.h"
#include "superion/drivers/cloud_source.h"
#include "superion/drivers/frame_source.h"

namespace superion::runtime {

template <class T>
class Mailbox {
 public:
  explicit Mailbox(bool lossless) : lossless_(lossless) {}
  // Returns false when stopping.
  bool put(T item, const std::function<bool()>& stopping) {
    std::unique_lock lock(mutex_);
    if (lossless_) {
      while (slot_ && !stopping()) taken_.wait_for(lock, std::chrono::milliseconds(50));
      if (stopping()) return false;
    }
    slot_ = std::move(item);
    return true;
  }
  std::optional<T> take() {
    std::optional<T> out;
    {
      const std::lock_guard lock(mutex_);
      out.swap(slot_);
    }
    taken_.notify_one();
    return out;
  }

 private:
  bool lossless_;
  std::mutex mutex_;
  std::condition_variable taken_;
  std::optional<T> slot_;
};

// Runs `next` on a thread of its own until the context stops. `reopen` gives a fresh source after
// a failure of a live device (nullptr for files: they are not reopened).
template <class Item>
class SensorInput {
 public:
  using Next = std::function<Result<Item>()>;
  struct Source {
    Next next;
    std::function<bool()> finished;
    std::function<std::string()> describe;
  };
  using Open = std::function<Result<Source>()>;

  SensorInput(EngineContext& ctx, transport::WaitSet& wake, Open open, bool live, bool lossless, double retry_s,
              std::function<void(const Item&)> on_item = {})
      : ctx_(ctx), wake_(wake), open_(std::move(open)), live_(live), retry_s_(retry_s), mailbox_(lossless),
        on_item_(std::move(on_item)) {
    thread_ = std::thread([this] { loop(); });
  }
  ~SensorInput() {
    stop_ = true;
    if (thread_.joinable()) thread_.join();
  }
  SensorInput(const SensorInput&) = delete;
  SensorInput& operator=(const SensorInput&) = delete;

  std::optional<Item> take() { return mailbox_.take(); }

 private:
  void report(const std::string& what) {
    // A device that is gone fails on every try: the same error is reported once per 5 s.
    const auto now = std::chrono::steady_clock::now();
    if (what == last_report_ && now - last_report_at_ < std::chrono::seconds(5)) return;
    last_report_ = what;
    last_report_at_ = now;
    ctx_.report_error(what);
  }
  [[nodiscard]] bool done() const { return ctx_.stopping || stop_; }
  void sleep_s(double s) {
    const auto until = std::chrono::steady_clock::now() + std::chrono::duration_cast<std::chrono::steady_clock::duration>(std::chrono::duration<double>(s));
    while (!done() && std::chrono::steady_clock::now() < until) std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  void loop() {
    std::optional<Source> source;
    int consecutive_failures = 0;
    while (!done()) {
      if (!source) {
        auto opened = open_();
        if (!opened) {
          report(opened.error() + (live_ ? "; retrying" : ""));
          if (!live_) return;  // a file that cannot be opened does not appear by retrying
          sleep_s(retry_s_);
          continue;
        }
        source = std::move(opened).value();
        spdlog::info("input: {}", source->describe());
        consecutive_failures = 0;
      }
      auto item = source->next();
      if (!item) {
        if (source->finished()) {
          spdlog::info("{}: end of input", source->describe());
          return;
        }
        report(item.error());
        // A live device that fails several times in a row is gone: reopen it after retry_s.
        if (live_ && ++consecutive_failures >= 3) {
          source.reset();
          sleep_s(retry_s_);
        }
        continue;
      }
      consecutive_failures = 0;
      if (!mailbox_.put(item.value(), [this] { return done(); })) return;
      wake_.wake();
      if (on_item_) on_item_(item.value());  // after the hand-over: publishing never delays the pipeline
    }
  }

  EngineContext& ctx_;
  transport::WaitSet& wake_;
  Open open_;
  bool live_;
  double retry_s_;
  Mailbox<Item> mailbox_;
  std::function<void(const Item&)> on_item_;
  std::string last_report_;
  std::chrono::steady_clock::time_point last_report_at_;
  std::atomic<bool> stop_{false};
  std::thread thread_;
};

// The sources of a configuration. Files that must exist were checked when the configuration was
// loaded; a device that cannot open yet is retried.
std::unique_ptr<SensorInput<drivers::Frame>> make_camera_input(EngineContext& ctx, transport::WaitSet& wake, const InputConfig& c);
std::unique_ptr<SensorInput<drivers::CloudFrame>> make_cloud_input(EngineContext& ctx, transport::WaitSet& wake, const InputConfig& c);

}  // namespace superion::runtime
