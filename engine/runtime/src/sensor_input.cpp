#include "sensor_input.h"

#include "bag_sources.h"
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include "superion/drivers/stereo.h"
#include "superion/transport/cloud_conversions.h"
#include "superion/transport/image_conversions.h"

namespace superion::runtime {
namespace {

template <class Item, class SourcePtr>
Result<typename SensorInput<Item>::Source> wrap(Result<SourcePtr> opened) {
  if (!opened) return opened.status();
  std::shared_ptr<typename SourcePtr::element_type> s = std::move(opened).value();
  return typename SensorInput<Item>::Source{[s] { return s->next(); }, [s] { return s->finished(); }, [s] { return s->describe(); }};
}

std::string bag_topic_of(const InputConfig& c) { return c.bag_topic.empty() ? c.topic : c.bag_topic; }

}  // namespace

std::unique_ptr<SensorInput<drivers::Frame>> make_camera_input(EngineContext& ctx, transport::WaitSet& wake, const InputConfig& c) {
  using Input = SensorInput<drivers::Frame>;
  Input::Open open;
  bool live = false;
  if (c.source == "video") {
    // A video file is paced at rate_hz; a device or stream paces itself.
    const bool file = std::filesystem::is_regular_file(c.uri);
    live = !file;
    open = [c, file] { return wrap<drivers::Frame>(drivers::open_video_capture(c.uri, file ? c.rate_hz : 0)); };
  } else if (c.source == "folder") {
    open = [c] { return wrap<drivers::Frame>(drivers::open_image_folder(c.folder, c.rate_hz, c.loop)); };
  } else if (c.source == "bag") {
    open = [c] { return wrap<drivers::Frame>(open_bag_frames(c.bag, bag_topic_of(c), c.rate, c.loop)); };
  } else {
    throw std::invalid_argument("auv.camera.source: '" + c.source + "' is not a camera source");
  }
  std::function<void(const drivers::Frame&)> publish;
  if (c.publish) {
    auto writer = std::make_shared<transport::Writer<msg::Image>>(ctx.participant, c.topic, transport::Qos::sensor(2));
    publish = [writer, &ctx](const drivers::Frame& f) {
      auto m = transport::to_image_msg(f.image, {transport::to_time_msg(f.stamp_ns), "camera"}, "bgr8");
      if (!m) {
        ctx.report_error("camera frame not published: " + m.error());
      } else if (Status s = writer->write(m.value()); !s) {
        ctx.report_error(s.message());
      }
    };
  }
  return std::make_unique<Input>(ctx, wake, open, live, c.source == "bag" && c.rate <= 0, c.retry_s, publish);
}

std::unique_ptr<SensorInput<drivers::CloudFrame>> make_cloud_input(EngineContext& ctx, transport::WaitSet& wake, const InputConfig& c) {
  using Input = SensorInput<drivers::CloudFrame>;
  Input::Open open;
  bool live = false;
  if (c.source == "folder") {
    open = [c] { return wrap<drivers::CloudFrame>(drivers::open_cloud_folder(c.folder, c.rate_hz, c.loop)); };
  } else if (c.source == "stereo") {
    // The calibration is read once, at start: a broken one is a configuration error.
    auto calibration = drivers::load_stereo_calibration(c.calibration);
    if (!calibration) throw std::invalid_argument("hrov.cloud.calibration: " + calibration.error());
    auto maker = drivers::StereoCloudMaker::create(calibration.value(), c.stereo);
    if (!maker) throw std::invalid_argument("hrov.cloud: " + maker.error());
    const drivers::StereoCloudMaker m = maker.value();
    live = c.folder.empty();
    if (live) {
      open = [c, m] { return wrap<drivers::CloudFrame>(drivers::open_stereo_devices(c.uri, c.right_uri, m, c.rate_hz)); };
    } else {
      open = [c, m] { return wrap<drivers::CloudFrame>(drivers::open_stereo_folder(c.folder, m, c.rate_hz, c.loop)); };
    }
  } else if (c.source == "bag") {
    open = [c] { return wrap<drivers::CloudFrame>(open_bag_clouds(c.bag, bag_topic_of(c), c.rate, c.loop)); };
  } else {
    throw std::invalid_argument("hrov.cloud.source: '" + c.source + "' is not a cloud source");
  }
  std::function<void(const drivers::CloudFrame&)> publish;
  if (c.publish) {
    auto writer = std::make_shared<transport::Writer<msg::PointCloud2>>(ctx.participant, c.topic, transport::Qos::sensor(2));
    publish = [writer, &ctx](const drivers::CloudFrame& f) {
      if (Status s = writer->write(transport::to_cloud_msg(*f.cloud, {transport::to_time_msg(f.stamp_ns), "stereo"})); !s) {
        ctx.report_error(s.message());
      }
    };
  }
  return std::make_unique<Input>(ctx, wake, open, live, c.source == "bag" && c.rate <= 0, c.retry_s, publish);
}

}  // namespace superion::runtime
