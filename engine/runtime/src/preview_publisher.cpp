#include "preview_publisher.h"

#include <opencv2/imgproc.hpp>

#include "superion/transport/image_conversions.h"

namespace superion::runtime {

PreviewPublisher::PreviewPublisher(EngineContext& ctx, const AuvConfig& cfg)
    : ctx_(ctx), cfg_(cfg), writer_(ctx.participant, transport::topics::kAuvPreview, transport::Qos::sensor(1)) {
  if (cfg_.preview_rate_hz > 0) thread_ = std::thread([this] { loop(); });
}

PreviewPublisher::~PreviewPublisher() {
  {
    const std::lock_guard lock(mutex_);
    stop_ = true;
  }
  ready_.notify_one();
  if (thread_.joinable()) thread_.join();
}

void PreviewPublisher::offer(const cv::Mat& bgr, std::int64_t stamp_ns) {
  if (cfg_.preview_rate_hz <= 0) return;
  const double now = wall_s();
  if (now - last_offer_s_ < 1.0 / cfg_.preview_rate_hz) return;  // rate-limited where the frames come in
  last_offer_s_ = now;
  {
    const std::lock_guard lock(mutex_);
    pending_.emplace(bgr, stamp_ns);
  }
  ready_.notify_one();
}

void PreviewPublisher::loop() {
  for (;;) {
    std::pair<cv::Mat, std::int64_t> frame;
    {
      std::unique_lock lock(mutex_);
      ready_.wait(lock, [this] { return stop_ || pending_.has_value(); });
      if (stop_) return;
      frame = std::move(*pending_);
      pending_.reset();
    }
    cv::Mat small;
    const double scale = static_cast<double>(cfg_.preview_width_px) / frame.first.cols;
    cv::resize(frame.first, small, {}, scale, scale, cv::INTER_AREA);
    auto jpeg = transport::to_compressed_msg(small, {transport::to_time_msg(frame.second), "camera"}, cfg_.preview_jpeg_quality);
    if (!jpeg) {
      ctx_.report_error("preview: " + jpeg.error());
    } else if (Status s = writer_.write(jpeg.value()); !s) {
      ctx_.report_error(s.message());
    }
  }
}

}  // namespace superion::runtime
