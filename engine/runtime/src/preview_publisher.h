#pragma once
// Private: the JPEG preview for the console, on a thread of its own. The AUV pipeline hands it
// the newest frame (a reference-counted cv::Mat, no copy) and goes on: resizing and encoding
// (a few ms) never delay a velocity command. At most rate_hz previews; frames in between are
// dropped.
#include <opencv2/core.hpp>

#include <condition_variable>
#include <mutex>
#include <optional>
#include <thread>

#include "engine_context.h"

namespace superion::runtime {

class PreviewPublisher {
 public:
  PreviewPublisher(EngineContext& ctx, const AuvConfig& cfg);
  ~PreviewPublisher();
  PreviewPublisher(const PreviewPublisher&) = delete;
  PreviewPublisher& operator=(const PreviewPublisher&) = delete;

  // The frame must not be written to afterwards (the pipeline never writes to a received frame).
  void offer(const cv::Mat& bgr, std::int64_t stamp_ns);

 private:
  void loop();

  EngineContext& ctx_;
  const AuvConfig& cfg_;
  transport::Writer<msg::CompressedImage> writer_;
  std::mutex mutex_;
  std::condition_variable ready_;
  std::optional<std::pair<cv::Mat, std::int64_t>> pending_;
  double last_offer_s_ = -1e18;
  bool stop_ = false;
  std::thread thread_;
};

}  // namespace superion::runtime
