#pragma once
// A bounded FIFO between the thread that takes samples from DDS and the thread that writes the
// bag. Bounded in items and in bytes. A push that does not fit is refused at once (the caller
// counts it as dropped): the taking thread never blocks on the disk, and nothing is lost silently.
#include <chrono>
#include <condition_variable>
#include <cstddef>
#include <deque>
#include <mutex>
#include <utility>

namespace superion::record {

template <class T>
class BoundedQueue {
 public:
  BoundedQueue(std::size_t max_items, std::size_t max_bytes) : max_items_(max_items), max_bytes_(max_bytes) {}
  BoundedQueue(const BoundedQueue&) = delete;
  BoundedQueue& operator=(const BoundedQueue&) = delete;

  // Appends item (moved from only when accepted). false: the queue is full or closed; item is
  // left as it was. An item larger than max_bytes is accepted into an empty queue, so that one
  // huge sample cannot block a topic for ever.
  bool push(T& item, std::size_t bytes) {
    {
      const std::lock_guard lock(mutex_);
      if (closed_) return false;
      const bool fits = items_.empty() || (items_.size() < max_items_ && bytes_ + bytes <= max_bytes_);
      if (!fits) return false;
      items_.push_back({std::move(item), bytes});
      bytes_ += bytes;
      if (bytes_ > peak_bytes_) peak_bytes_ = bytes_;
    }
    ready_.notify_one();
    return true;
  }

  // Waits up to timeout for items and moves all of them to the end of out. false when the queue
  // is closed and empty: the consumer is done.
  template <class Out>
  bool pop_all(Out& out, std::chrono::milliseconds timeout) {
    std::unique_lock lock(mutex_);
    ready_.wait_for(lock, timeout, [&] { return !items_.empty() || closed_; });
    if (items_.empty()) return !closed_;
    for (auto& e : items_) out.push_back(std::move(e.item));
    items_.clear();
    bytes_ = 0;
    return true;
  }

  // No more pushes; pop_all() hands out what is left, then returns false.
  void close() {
    {
      const std::lock_guard lock(mutex_);
      closed_ = true;
    }
    ready_.notify_all();
  }

  [[nodiscard]] std::size_t bytes() const {
    const std::lock_guard lock(mutex_);
    return bytes_;
  }
  [[nodiscard]] std::size_t peak_bytes() const {
    const std::lock_guard lock(mutex_);
    return peak_bytes_;
  }

 private:
  struct Entry {
    T item;
    std::size_t bytes;
  };
  const std::size_t max_items_;
  const std::size_t max_bytes_;
  mutable std::mutex mutex_;
  std::condition_variable ready_;
  std::deque<Entry> items_;
  std::size_t bytes_ = 0;
  std::size_t peak_bytes_ = 0;
  bool closed_ = false;
};

}  // namespace superion::record
