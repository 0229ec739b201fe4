#include "auv_pipeline.h"

#include <deque>

#include "background_worker.h"
#include "bag_sources.h"
#include "frame_pool.h"
#include "preview_publisher.h"
#include "sensor_input.h"
#include "superion/servo/ibvs_controller.h"
#include "superion/vision/target_tracker.h"
#include "vehicle_output.h"
#include "wire_mapping.h"

namespace superion::runtime {
namespace {

// Decoded frames kept for reuse: the pool grows to what is held at once (the frame buffer,
// frame_buffer_s of frames, plus the tracker's, the preview's and the one being decoded); this
// bounds it (5 s at 100 Hz).
constexpr std::size_t kFramePoolMax = 512;

// DAT's periodic re-detections run on a background thread (BackgroundWorker), not on the frame's.
vision::TargetTrackerConfig with_handed_out_redetections(vision::TargetTrackerConfig c) {
  c.hand_out_redetections = true;
  return c;
}

using RedetectionWorker = BackgroundWorker<vision::RedetectionJob, Result<vision::DetectionResult>>;

struct BufferedFrame {
  cv::Mat image;  // BGR
  std::int64_t stamp_ns = 0;
};

}  // namespace

struct AuvPipeline::Impl {
  EngineContext& ctx;
  const AuvConfig& cfg;
  transport::WaitSet waitset;
  Inbox inbox;
  std::unique_ptr<transport::Reader<msg::Image>> camera;      // source dds
  std::unique_ptr<SensorInput<drivers::Frame>> camera_input;  // video, folder, bag
  transport::Reader<msg::Range> altitude;
  transport::Writer<msg::TrackState> track_writer;
  transport::Writer<msg::IbvsState> ibvs_writer;
  VehicleOutput vehicle;
  PreviewPublisher preview;
  vision::TargetTracker tracker;
  servo::IbvsController ibvs;
  std::deque<BufferedFrame> frames;
  transport::Sample<msg::Image> camera_sample;  // reused: its storage stays between frames
  FramePool frame_pool{kFramePoolMax};
  cv::Mat convert_scratch;
  std::optional<vision::TrackFrame> last_track;
  std::int64_t last_track_stamp_ns = 0;  // the frame's stamp: names it in messages and ROIs
  double last_track_time_s = 0;          // when it was taken, on this clock: the features' age for IBVS
  std::optional<double> altitude_m;
  double altitude_received_s = -1e18;
  double last_frame_received_s = -1e18;
  double last_control_s = -1e18;
  RateMeter frame_meter, control_meter;
  std::mutex velocity_mutex;
  // Last: stopped (joined) before anything its jobs or its wake-up use is destroyed.
  RedetectionWorker redetection{[](const vision::RedetectionJob& job) { return job.run(); }, [this] { waitset.wake(); }};

  explicit Impl(EngineContext& c)
      : ctx(c),
        cfg(c.config.auv_config),
        waitset(c.participant),
        inbox(&waitset),
        altitude(c.participant, cfg.altitude_topic, transport::Qos::sensor(4)),
        track_writer(c.participant, transport::topics::kAuvTrackState, transport::Qos::state()),
        ibvs_writer(c.participant, transport::topics::kAuvIbvsState, transport::Qos::state()),
        vehicle(c.participant, cfg),
        preview(c, cfg),
        tracker(with_handed_out_redetections(cfg.dat)),
        ibvs(cfg.ibvs) {
    if (cfg.camera.source == "dds") {
      camera = std::make_unique<transport::Reader<msg::Image>>(c.participant, cfg.camera.topic, transport::Qos::sensor(2));
      waitset.attach(*camera);
    }
    waitset.attach(altitude);
  }
  // The driver thread starts last, once everything it wakes exists.
  void start_inputs() {
    if (cfg.camera.source != "dds") camera_input = make_camera_input(ctx, waitset, cfg.camera);
  }

  msg::Header header(std::int64_t stamp_ns, const char* frame) const { return {to_time_msg(stamp_ns), frame}; }

  // Every velocity goes out here, under one lock, and is zero while the e-stop is latched: the
  // command thread sets the latch before it publishes its zero, so nothing non-zero follows it.
  void publish_velocity(const servo::Twist& requested, std::int64_t stamp_ns) {
    const std::lock_guard lock(velocity_mutex);
    const servo::Twist v = ctx.estop ? servo::Twist::Zero() : requested;
    if (Status s = vehicle.publish(v, stamp_ns); !s) ctx.report_error(s.message());
  }

  void handle_commands() {
    while (auto c = inbox.pop()) {
      switch (c->kind) {
        case msg::CommandKind::select_roi: select_roi(*c); break;
        case msg::CommandKind::engage_servo:
          if (ctx.estop) {
            ctx.ack(*c, false, "e-stop is latched: reset first");
          } else if (!tracker.started()) {
            ctx.ack(*c, false, "no target: select an ROI first");
          } else {
            ibvs.engage();
            ctx.ack(*c, true, "servoing engaged");
          }
          break;
        case msg::CommandKind::disengage_servo:
          ibvs.disengage();
          publish_velocity(servo::Twist::Zero(), wall_ns());
          ctx.ack(*c, true, "servoing disengaged");
          break;
        default: ctx.ack(*c, false, "not an AUV command"); break;
      }
    }
  }

  void select_roi(const msg::OperatorCommand& c) {
    // The ROI is in pixels of the frame it was drawn on: find that frame (exact stamp), or the
    // newest frame when the console sent no stamp.
    const std::int64_t want = to_ns(c.roi_frame_stamp);
    const BufferedFrame* frame = nullptr;
    for (const auto& f : frames) {
      if (f.stamp_ns == want) frame = &f;
    }
    if (frame == nullptr && want == 0 && !frames.empty()) frame = &frames.back();
    if (frame == nullptr) {
      ctx.ack(c, false, frames.empty() ? "no camera frame yet" : "the frame the ROI was drawn on is no longer buffered");
      return;
    }
    const cv::Rect2d roi(c.roi.x, c.roi.y, c.roi.width, c.roi.height);
    const cv::Rect2d image(0, 0, frame->image.cols, frame->image.rows);
    if ((roi & image).area() < roi.area() * 0.999) {
      ctx.ack(c, false, cv::format("ROI %.0fx%.0f at (%.0f, %.0f) is outside the %dx%d image", roi.width, roi.height, roi.x,
                                   roi.y, frame->image.cols, frame->image.rows));
      return;
    }
    ibvs.disengage();  // a new target: the operator engages again
    publish_velocity(servo::Twist::Zero(), wall_ns());
    auto started = tracker.start(frame->image, roi);
    if (!started) {
      ctx.ack(c, false, "target model: " + started.error());
      return;
    }
    last_track = started.value();
    last_track_stamp_ns = frame->stamp_ns;
    last_track_time_s = cfg.camera.source == "bag" ? last_frame_received_s : static_cast<double>(frame->stamp_ns) * 1e-9;
    track_writer.write(to_track_state(started.value(), header(frame->stamp_ns, "camera")));
    const auto q = tracker.model_quality();
    ctx.ack(c, true, q.textured ? cv::format("target model: %d keypoints", q.keypoints)
                                : std::string{cfg.dat.colour_search
                                                  ? "target accepted for tracking, but textureless: if lost, it is searched for by its colours only"
                                                  : "target accepted for tracking, but textureless: it cannot be re-detected"});
  }

  // A frame: DAT's estimate, then at once the IBVS step and its velocity command (the latency that
  // matters), then the states, then the rest of DAT's work on the frame (learning, a periodic
  // re-detection); the preview is handed to its own thread. No copy of the frame is made here.
  void on_frame(const cv::Mat& bgr, std::int64_t stamp) {
    frame_meter.tick();
    last_frame_received_s = wall_s();
    if (!frames.empty() && stamp < frames.back().stamp_ns) frames.clear();  // time went back: a looped bag, a restarted camera
    frames.push_back({bgr, stamp});
    while (!frames.empty() && static_cast<double>(stamp - frames.front().stamp_ns) * 1e-9 > cfg.frame_buffer_s) frames.pop_front();
    if (tracker.started()) {
      const vision::TrackFrame tf = tracker.process(bgr);
      if (!tf.note.empty() && (!tf.has_target() || tf.mode == vision::TrackMode::hold)) spdlog::debug("DAT: {}", tf.note);
      if (!tf.has_target()) ibvs.notify_target_lost();
      last_track = tf;
      last_track_stamp_ns = stamp;
      // A recorded frame's stamp is of the trial, not of now: its age counts from its delivery.
      last_track_time_s = cfg.camera.source == "bag" ? last_frame_received_s : static_cast<double>(stamp) * 1e-9;
      control(stamp);
      track_writer.write(to_track_state(tf, header(stamp, "camera")));
      // Off the frame's path: the tracker's learning and a due periodic re-detection, after the
      // command and the states are out.
      const vision::FrameFollowUp follow_up = tracker.finish_frame();
      if (!follow_up.note.empty()) spdlog::debug("DAT: {}", follow_up.note);
      if (std::optional<vision::RedetectionJob> job = tracker.take_redetection()) {
        const vision::RedetectionJob kept = *job;  // a header and a shared pointer: cheap
        if (!redetection.post(std::move(*job))) {
          tracker.finish_redetection(kept, Result<vision::DetectionResult>::error("the worker is busy"));
        }
      }
    }
    preview.offer(bgr, stamp);
  }

  void on_message(const transport::Sample<msg::Image>& sample) {
    cv::Mat& bgr = frame_pool.acquire(static_cast<int>(sample.data.height), static_cast<int>(sample.data.width), CV_8UC3);
    const Status converted = image_to_bgr(sample.data, bgr, convert_scratch);
    if (!converted) {
      ctx.report_error("camera frame rejected: " + converted.message());
      return;
    }
    const std::int64_t stamp = to_ns(sample.data.header.stamp) != 0 ? to_ns(sample.data.header.stamp) : sample.info.source_timestamp_ns;
    on_frame(bgr, stamp);
    frame_pool.replenish();  // after the command: the next frames find a buffer ready
  }

  // One IBVS step on the newest track. A tracked frame steps at once (control(frame stamp));
  // the watchdog steps when no step ran for a control period (control(0)): with frames older than
  // max_frame_age_s it has no features, so the command is zero.
  void control(std::int64_t frame_stamp_ns) {
    const double now = wall_s();
    last_control_s = now;
    control_meter.tick();
    if (ctx.estop && ibvs.engaged()) ibvs.disengage();
    std::optional<servo::FeatureObservation> features;
    const bool fresh = now - last_frame_received_s <= cfg.max_frame_age_s;
    if (fresh && last_track && last_track->has_target()) {
      servo::FeatureObservation obs;
      for (std::size_t i = 0; i < 4; ++i) obs.corners_px[i] = {last_track->corners[i].x, last_track->corners[i].y};
      obs.stamp_s = last_track_time_s;
      features = obs;
    }
    servo::DepthInput depth;
    if (altitude_m && now - altitude_received_s <= cfg.max_altitude_age_s) depth.altitude_m = altitude_m;
    const servo::IbvsState st = ibvs.update(features, depth, now);
    const bool commanding = st.status == servo::ServoStatus::commanding && !ctx.estop;
    publish_velocity(commanding ? st.velocity : servo::Twist::Zero(), wall_ns());
    // Stamped with the frame whose features it used (the watchdog's repeat of a fresh frame too),
    // so that a reader can tell the frame -> command latency; a step without features: now.
    const std::int64_t state_stamp = frame_stamp_ns != 0 ? frame_stamp_ns : (features ? last_track_stamp_ns : wall_ns());
    ibvs_writer.write(to_ibvs_state(st, header(state_stamp, "camera")));
    if (st.appearance_update && last_track && !frames.empty()) {
      if (Status s = tracker.update_model(frames.back().image, last_track->box); !s) {
        spdlog::info("appearance update refused: {}", s.message());
      }
    }
  }

  void run() {
    std::vector<transport::Sample<msg::Range>> ranges;
    const auto period = std::chrono::duration<double>(1.0 / cfg.control_rate_hz);
    while (!ctx.stopping) {
      waitset.wait(std::chrono::duration_cast<std::chrono::nanoseconds>(period));
      handle_commands();
      if (auto done = redetection.collect()) {
        const vision::FrameFollowUp follow_up = tracker.finish_redetection(done->first, done->second);
        if (!follow_up.note.empty()) spdlog::debug("DAT: {}", follow_up.note);
      }
      ranges.clear();
      altitude.take(ranges);
      for (const auto& r : ranges) {
        if (std::isfinite(r.data.range) && r.data.range >= r.data.min_range && r.data.range <= r.data.max_range) {
          altitude_m = r.data.range;
          altitude_received_s = wall_s();
        }
      }
      if (camera) {
        // Only the newest frame is decoded and processed: a late frame is worth nothing to the
        // servo loop.
        const bool got = camera->take_newest(camera_sample);
        if (got) on_message(camera_sample);
      } else if (camera_input) {
        if (auto f = camera_input->take()) on_frame(f->image, f->stamp_ns);
      }
      if (wall_s() - last_control_s >= 1.0 / cfg.control_rate_hz) control(0);  // the watchdog tick
    }
  }
};

AuvPipeline::AuvPipeline(EngineContext& context) : impl_(std::make_unique<Impl>(context)) { impl_->start_inputs(); }
AuvPipeline::~AuvPipeline() = default;
Inbox& AuvPipeline::inbox() { return impl_->inbox; }
void AuvPipeline::run() { impl_->run(); }
void AuvPipeline::publish_zero_velocity(const char* why) {
  spdlog::info("zero velocity: {}", why);
  impl_->publish_velocity(servo::Twist::Zero(), wall_ns());
}
float AuvPipeline::frame_rate() { return impl_->frame_meter.sample(); }
float AuvPipeline::control_rate() { return impl_->control_meter.sample(); }

}  // namespace superion::runtime
