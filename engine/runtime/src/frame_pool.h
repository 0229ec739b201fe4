#pragma once
// Private: the decoded camera frames of a pipeline, whose buffers are reused once nobody else holds
// them. A frame is shared by reference after decoding (the frame buffer, the tracker, the preview
// thread); a buffer that only the pool still references is free to be overwritten. The first touch
// of a fresh 640x480 BGR buffer costs 225 page faults, 2-4 ms on the development machine
// (docs/engine.md, "Latency"): with a steady stream of same-sized frames the pool allocates
// nothing on the frame's path, and replenish(), called after the frame's command is out, keeps a
// few free buffers ready, already touched, while the pool grows to what the frame buffer holds.
#include <opencv2/core/mat.hpp>

#include <cstddef>
#include <vector>

namespace superion::runtime {

class FramePool {
 public:
  // max_buffers: the most buffers kept (beyond it, every kept one still held elsewhere, a fresh
  // unpooled buffer is given); spare: free buffers replenish() keeps ready.
  explicit FramePool(std::size_t max_buffers, std::size_t spare = 4) : max_(max_buffers), spare_(spare) {}

  // A buffer of this size and type that no one else references (already of that size when the
  // pool had one): decode into it. The reference is valid until the next acquire() or replenish().
  cv::Mat& acquire(int rows, int cols, int type) {
    rows_ = rows, cols_ = cols, type_ = type;
    cv::Mat* other = nullptr;
    for (cv::Mat& m : mats_) {
      if (!is_free(m)) continue;
      if (fits(m)) return m;
      if (other == nullptr) other = &m;
    }
    cv::Mat& m = other != nullptr ? *other : (mats_.size() < max_ ? mats_.emplace_back() : overflow());
    m.create(rows, cols, type);
    ++allocations_;
    return m;
  }

  // Off the frame's path: makes sure `spare` free buffers of the last acquired size exist, each
  // written once so that its pages are mapped.
  void replenish() {
    if (rows_ <= 0 || cols_ <= 0) return;
    std::size_t ready = 0;
    for (const cv::Mat& m : mats_) ready += is_free(m) && fits(m) ? 1 : 0;
    while (ready < spare_ && mats_.size() < max_) {
      mats_.emplace_back(rows_, cols_, type_, cv::Scalar::all(0));
      ++ready;
    }
  }

  [[nodiscard]] std::size_t size() const { return mats_.size(); }
  // Buffers allocated on the frame's path (acquire found none free of the right size).
  [[nodiscard]] std::size_t allocations() const { return allocations_; }

 private:
  static bool is_free(const cv::Mat& m) {
    return m.u == nullptr || __atomic_load_n(&m.u->refcount, __ATOMIC_ACQUIRE) == 1;
  }
  bool fits(const cv::Mat& m) const { return m.rows == rows_ && m.cols == cols_ && m.type() == type_ && m.isContinuous(); }
  cv::Mat& overflow() {
    overflow_ = cv::Mat();  // unpooled: drops this pool's reference to the previous one
    return overflow_;
  }

  std::size_t max_;
  std::size_t spare_;
  std::vector<cv::Mat> mats_;
  cv::Mat overflow_;
  int rows_ = 0, cols_ = 0, type_ = 0;
  std::size_t allocations_ = 0;
};

}  // namespace superion::runtime
