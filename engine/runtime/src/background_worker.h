#pragma once
// Private: one background thread for a pipeline's heavy work that no command waits for (DAT's
// periodic re-detection: a SIFT search of the whole frame, tens of ms, which on the pipeline
// thread would delay the next frame; docs/engine.md, "Latency"). One job at a time: post() a job,
// the thread runs it and calls `done` (which wakes the pipeline), collect() gives the finished job
// back on the pipeline's thread. The thread runs below the pipeline's priority: at normal
// scheduling and niceness 10, also when the engine's threads are SCHED_FIFO.
#include <pthread.h>
#include <sched.h>
#include <sys/resource.h>
#include <unistd.h>

#include <condition_variable>
#include <functional>
#include <mutex>
#include <optional>
#include <thread>

namespace superion::runtime {

template <class Job, class Output>
class BackgroundWorker {
 public:
  using Run = std::function<Output(const Job&)>;
  BackgroundWorker(Run run, std::function<void()> done) : run_(std::move(run)), done_(std::move(done)) {
    thread_ = std::thread([this] { loop(); });
  }
  ~BackgroundWorker() {
    {
      const std::lock_guard lock(mutex_);
      stop_ = true;
    }
    wake_.notify_one();
    thread_.join();
  }
  BackgroundWorker(const BackgroundWorker&) = delete;
  BackgroundWorker& operator=(const BackgroundWorker&) = delete;

  // False (job not taken) while another job is queued, running or not yet collected.
  bool post(Job job) {
    {
      const std::lock_guard lock(mutex_);
      if (job_ || finished_) return false;
      job_ = std::move(job);
    }
    wake_.notify_one();
    return true;
  }
  // The finished job and its output, once.
  std::optional<std::pair<Job, Output>> collect() {
    const std::lock_guard lock(mutex_);
    std::optional<std::pair<Job, Output>> out = std::move(finished_);
    finished_.reset();
    return out;
  }
  [[nodiscard]] bool idle() const {
    const std::lock_guard lock(mutex_);
    return !job_ && !running_ && !finished_;
  }

 private:
  void loop() {
    sched_param normal{};
    pthread_setschedparam(pthread_self(), SCHED_OTHER, &normal);  // below a SCHED_FIFO pipeline
    setpriority(PRIO_PROCESS, static_cast<id_t>(gettid()), 10);  // and below its normal-priority peers
    for (;;) {
      std::optional<Job> job;
      {
        std::unique_lock lock(mutex_);
        wake_.wait(lock, [this] { return stop_ || job_.has_value(); });
        if (stop_) return;
        job.swap(job_);
        running_ = true;
      }
      Output output = run_(*job);
      {
        const std::lock_guard lock(mutex_);
        finished_.emplace(std::move(*job), std::move(output));
        running_ = false;
      }
      if (done_) done_();
    }
  }

  Run run_;
  std::function<void()> done_;
  mutable std::mutex mutex_;
  std::condition_variable wake_;
  std::optional<Job> job_;
  std::optional<std::pair<Job, Output>> finished_;
  bool running_ = false;
  bool stop_ = false;
  std::thread thread_;
};

}  // namespace superion::runtime
