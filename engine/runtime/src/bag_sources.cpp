#include "bag_sources.h"

#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <opencv2/imgproc.hpp>

#include <chrono>
#include <thread>

#include "superion/bag/bag_reader.h"
#include "superion/bag/names.h"
#include "superion/transport/cdr.h"
#include "superion/transport/cloud_conversions.h"
#include "superion/transport/image_conversions.h"
#include "superion/transport/stamps.h"

namespace superion::runtime {
namespace {

using Clock = std::chrono::steady_clock;

// The messages of one topic of a bag, paced by their receive times scaled by 1/rate.
class BagTopic {
 public:
  static Result<BagTopic> open(const std::filesystem::path& folder, const std::string& topic, const std::string& want_type,
                               double rate, bool loop) {
    auto reader = bag::BagReader::open(folder);
    if (!reader) return Result<BagTopic>::error("bag '" + folder.string() + "': " + reader.error());
    // Either name form: "/superion/auv/camera/image" or "rt/superion/auv/camera/image".
    const std::string ros = bag::ros_topic_from_dds(topic).value_or(topic);
    std::string found_type;
    std::string topics;
    for (const auto& t : reader.value()->summary().topics) {
      topics += (topics.empty() ? "" : ", ") + t.info.name;
      if (t.info.name == ros) found_type = t.info.type;
    }
    if (found_type.empty()) return Result<BagTopic>::error("bag '" + folder.string() + "': no topic " + ros + " (it has: " + topics + ")");
    if (found_type != want_type) {
      return Result<BagTopic>::error("bag '" + folder.string() + "': topic " + ros + " holds " + found_type + ", not " + want_type);
    }
    return BagTopic(folder, std::move(reader).value(), ros, rate, loop);
  }

  // The next stored message of the topic (paced). At the end of a bag played once: the error
  // "<bag> <topic>: end of input", and finished() from then on.
  Result<bag::BagMessage> next() {
    using R = Result<bag::BagMessage>;
    if (finished_) return R::error(describe() + ": end of input");
    bag::BagMessage m;
    for (;;) {
      auto more = reader_->next(m);
      if (!more) return R::error(describe() + ": " + more.error());
      if (!more.value()) {
        if (!loop_) {
          finished_ = true;
          return R::error(describe() + ": end of input");
        }
        if (Status s = reader_->seek(0); !s) return R::error(describe() + ": " + s.message());
        first_ns_ = -1;
        continue;
      }
      if (m.topic != topic_) continue;
      pace(m.receive_timestamp_ns);
      return m;
    }
  }
  [[nodiscard]] bool finished() const { return finished_; }
  [[nodiscard]] std::string describe() const { return "bag '" + folder_.string() + "' " + topic_; }

 private:
  BagTopic(std::filesystem::path folder, std::unique_ptr<bag::BagReader> reader, std::string topic, double rate, bool loop)
      : folder_(std::move(folder)), reader_(std::move(reader)), topic_(std::move(topic)), rate_(rate), loop_(loop) {}
  void pace(std::int64_t t_ns) {
    if (rate_ <= 0) return;
    if (first_ns_ < 0) {
      first_ns_ = t_ns;
      start_ = Clock::now();
    }
    const double offset_s = static_cast<double>(t_ns - first_ns_) * 1e-9 / rate_;
    std::this_thread::sleep_until(start_ + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(offset_s)));
  }

  std::filesystem::path folder_;
  std::unique_ptr<bag::BagReader> reader_;
  std::string topic_;
  double rate_;
  bool loop_;
  bool finished_ = false;
  std::int64_t first_ns_ = -1;
  Clock::time_point start_;
};

std::int64_t stamp_of(const msg::Header& h, const bag::BagMessage& m) {
  const std::int64_t s = transport::to_ns(h.stamp);
  return s != 0 ? s : m.receive_timestamp_ns;
}

class BagFrameSource final : public drivers::FrameSource {
 public:
  explicit BagFrameSource(BagTopic topic) : topic_(std::move(topic)) {}
  Result<drivers::Frame> next() override {
    auto m = topic_.next();
    if (!m) return m.status();
    const bag::BagMessage& bm = m.value();
    auto image = transport::from_cdr<msg::Image>(bm.data);
    if (!image) return Result<drivers::Frame>::error(describe() + ": message at " + std::to_string(bm.receive_timestamp_ns) + " ns: " + image.error());
    auto bgr = image_to_bgr(image.value());
    if (!bgr) return Result<drivers::Frame>::error(describe() + ": " + bgr.error());
    return drivers::Frame{bgr.value(), stamp_of(image.value().header, bm), seq_++};
  }
  [[nodiscard]] bool finished() const override { return topic_.finished(); }
  [[nodiscard]] std::string describe() const override { return topic_.describe(); }

 private:
  BagTopic topic_;
  std::uint64_t seq_ = 0;
};

class BagCloudSource final : public drivers::CloudSource {
 public:
  explicit BagCloudSource(BagTopic topic) : topic_(std::move(topic)) {}
  Result<drivers::CloudFrame> next() override {
    auto m = topic_.next();
    if (!m) return m.status();
    const bag::BagMessage& bm = m.value();
    auto message = transport::from_cdr<msg::PointCloud2>(bm.data);
    if (!message) return Result<drivers::CloudFrame>::error(describe() + ": " + message.error());
    auto cloud = std::make_shared<recognition::InputCloud>();
    if (Status s = transport::from_cloud_msg(message.value(), *cloud); !s) return Result<drivers::CloudFrame>::error(describe() + ": " + s.message());
    return drivers::CloudFrame{cloud, stamp_of(message.value().header, bm), seq_++, "message " + std::to_string(seq_)};
  }
  [[nodiscard]] bool finished() const override { return topic_.finished(); }
  [[nodiscard]] std::string describe() const override { return topic_.describe(); }

 private:
  BagTopic topic_;
  std::uint64_t seq_ = 0;
};

}  // namespace

Status image_to_bgr(const msg::Image& image, cv::Mat& out, cv::Mat& scratch) {
  const std::string& e = image.encoding;
  if (e == "bgr8" || e == "8UC3") return transport::from_image_msg(image, out);
  if (Status s = transport::from_image_msg(image, scratch); !s) return s;
  if (e == "rgb8") {
    cv::cvtColor(scratch, out, cv::COLOR_RGB2BGR);
  } else if (e == "bgra8" || e == "8UC4") {
    cv::cvtColor(scratch, out, cv::COLOR_BGRA2BGR);
  } else if (e == "rgba8") {
    cv::cvtColor(scratch, out, cv::COLOR_RGBA2BGR);
  } else if (e == "mono8" || e == "8UC1") {
    cv::cvtColor(scratch, out, cv::COLOR_GRAY2BGR);
  } else if (e == "mono16" || e == "16UC1") {
    cv::Mat grey;
    scratch.convertTo(grey, CV_8U, 1.0 / 257.0);
    cv::cvtColor(grey, out, cv::COLOR_GRAY2BGR);
  } else {
    return Status::error("camera: encoding " + e + " is not a camera image");
  }
  return Status::ok();
}

Result<cv::Mat> image_to_bgr(const msg::Image& image) {
  cv::Mat out;
  cv::Mat scratch;
  if (Status s = image_to_bgr(image, out, scratch); !s) return Result<cv::Mat>::error(s.message());
  return out;
}

Result<std::unique_ptr<drivers::FrameSource>> open_bag_frames(const std::filesystem::path& bag, const std::string& topic,
                                                               double rate, bool loop) {
  auto t = BagTopic::open(bag, topic, "sensor_msgs/msg/Image", rate, loop);
  if (!t) return t.status();
  return std::unique_ptr<drivers::FrameSource>{std::make_unique<BagFrameSource>(std::move(t).value())};
}

Result<std::unique_ptr<drivers::CloudSource>> open_bag_clouds(const std::filesystem::path& bag, const std::string& topic,
                                                               double rate, bool loop) {
  auto t = BagTopic::open(bag, topic, "sensor_msgs/msg/PointCloud2", rate, loop);
  if (!t) return t.status();
  return std::unique_ptr<drivers::CloudSource>{std::make_unique<BagCloudSource>(std::move(t).value())};
}

}  // namespace superion::runtime
