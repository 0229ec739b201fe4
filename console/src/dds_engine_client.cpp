#include "superion/console/dds_engine_client.h"

#include <opencv2/core.hpp>

#include "superion/transport/image_conversions.h"
#include "superion/transport/participant.h"
#include "superion/transport/reader.h"
#include "superion/transport/topics.h"
#include "superion/transport/writer.h"

namespace superion::console {
namespace {

namespace topics = transport::topics;
using transport::Qos;

// JPEG/PNG preview -> RGB cells. A frame that does not decode is reported, never shown.
Result<PreviewFrame> decode_preview(const msg::CompressedImage& image) {
  auto mat = transport::from_compressed_msg(image);
  if (!mat) return Result<PreviewFrame>::error("preview not decoded: " + mat.error());
  const cv::Mat& m = mat.value();
  if (m.depth() != CV_8U || (m.channels() != 1 && m.channels() != 3))
    return Result<PreviewFrame>::error("preview is neither 8-bit grey nor 8-bit colour");
  PreviewFrame f;
  f.width = m.cols;
  f.height = m.rows;
  f.stamp = image.header.stamp;
  f.rgb.resize(static_cast<std::size_t>(m.cols) * static_cast<std::size_t>(m.rows) * 3);
  std::size_t o = 0;
  for (int r = 0; r < m.rows; ++r) {
    const std::uint8_t* row = m.ptr<std::uint8_t>(r);
    for (int c = 0; c < m.cols; ++c) {
      if (m.channels() == 3) {  // BGR -> RGB
        f.rgb[o++] = row[3 * c + 2];
        f.rgb[o++] = row[3 * c + 1];
        f.rgb[o++] = row[3 * c];
      } else {
        f.rgb[o++] = row[c];
        f.rgb[o++] = row[c];
        f.rgb[o++] = row[c];
      }
    }
  }
  return f;
}

// Takes every waiting sample; keeps the newest in `slot`.
template <class T>
void take_newest(transport::Reader<T>& reader, std::optional<T>& slot) {
  std::vector<transport::Sample<T>> samples;
  reader.take(samples, 64);
  if (!samples.empty()) slot = std::move(samples.back().data);
}

}  // namespace

struct DdsEngineClient::Impl {
  transport::Writer<msg::OperatorCommand> commands;
  transport::Writer<msg::Heartbeat> heartbeat;
  transport::Reader<msg::CompressedImage> preview;
  transport::Reader<msg::TrackState> track;
  transport::Reader<msg::IbvsState> ibvs;
  transport::Reader<msg::TwistStamped> velocity;
  transport::Reader<msg::RecognitionState> recognition;
  transport::Reader<msg::VehicleNavigation> auv_navigation;
  transport::Reader<msg::VehicleNavigation> hrov_navigation;
  transport::Reader<msg::CommandAck> acks;
  transport::Reader<msg::Heartbeat> heartbeats;
  transport::WaitSet waitset;
  std::uint64_t rejected_seen = 0;

  explicit Impl(transport::Participant& p)
      : commands(p, topics::kOperatorCommand, Qos::command()),
        heartbeat(p, topics::kHeartbeat, Qos::state()),
        preview(p, topics::kAuvPreview, Qos::sensor(1)),
        track(p, topics::kAuvTrackState, Qos::state()),
        ibvs(p, topics::kAuvIbvsState, Qos::state()),
        velocity(p, topics::kAuvVelocityCommand, Qos::sensor(1)),
        recognition(p, topics::kHrovRecognitionState, Qos::state()),
        auv_navigation(p, topics::kAuvNavigation, Qos::sensor(1)),
        hrov_navigation(p, topics::kHrovNavigation, Qos::sensor(1)),
        acks(p, topics::kCommandAck, topics::ack_qos()),
        // Heartbeats: depth 8, so a late console gets one from each engine.
        heartbeats(p, topics::kHeartbeat, Qos::state(8)),
        waitset(p) {
    for (const transport::ReaderBase* r : readers()) waitset.attach(*r);
  }

  std::vector<const transport::ReaderBase*> readers() const {
    return {&preview, &track, &ibvs, &velocity, &recognition, &auv_navigation, &hrov_navigation, &acks, &heartbeats};
  }
};

DdsEngineClient::DdsEngineClient(transport::Participant& participant)
    : impl_(std::make_unique<Impl>(participant)) {}

DdsEngineClient::~DdsEngineClient() = default;

Status DdsEngineClient::send(const msg::OperatorCommand& command) { return impl_->commands.write(command); }

Status DdsEngineClient::announce(const msg::Heartbeat& heartbeat) { return impl_->heartbeat.write(heartbeat); }

EngineUpdates DdsEngineClient::poll(std::chrono::milliseconds timeout) {
  auto& im = *impl_;
  im.waitset.wait(timeout);
  EngineUpdates u;
  std::optional<msg::CompressedImage> jpeg;
  take_newest(im.preview, jpeg);
  if (jpeg) {
    auto frame = decode_preview(*jpeg);
    if (frame) u.preview = std::move(frame.value());
    else u.errors.push_back(frame.error());
  }
  take_newest(im.track, u.track);
  take_newest(im.ibvs, u.ibvs);
  take_newest(im.velocity, u.auv_velocity);
  take_newest(im.recognition, u.recognition);
  take_newest(im.auv_navigation, u.auv_navigation);
  take_newest(im.hrov_navigation, u.hrov_navigation);
  std::vector<transport::Sample<msg::CommandAck>> acks;
  im.acks.take(acks, 256);
  for (auto& a : acks) u.acks.push_back(std::move(a.data));
  std::vector<transport::Sample<msg::Heartbeat>> beats;
  im.heartbeats.take(beats, 64);
  for (auto& b : beats) u.heartbeats.push_back(std::move(b.data));
  std::uint64_t rejected = 0;
  std::string last;
  for (const transport::ReaderBase* r : im.readers()) {
    rejected += r->rejected_count();
    if (r->rejected_count() > 0) last = r->topic_name() + ": " + r->last_rejection();
  }
  if (rejected != im.rejected_seen) {
    im.rejected_seen = rejected;
    u.errors.push_back("malformed sample rejected (" + last + ")");
  }
  return u;
}

}  // namespace superion::console
