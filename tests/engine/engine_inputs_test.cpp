// The engine's non-DDS inputs, in process (domains 100..105): an offline re-run from a bag of a
// simulated camera (issue [record] item 4: the track and IBVS outputs come out, as TwistStamped or
// as a COLA2 body velocity request), an image folder with a corrupt frame, a camera that is not
// there, a PCD folder for the H-ROV, and a textureless target covered for a moment (mode hold on
// the wire). Failures are reported in the heartbeat and the engine runs on.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <fstream>
#include <functional>
#include <limits>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <thread>

#include "superion/bag/bag_writer.h"
#include "superion/recognition/pcd_io.h"
#include "superion/runtime/engine.h"
#include "superion/servo/ibvs_config.h"
#include "superion/sim/seabed_world.h"
#include "superion/sim/underwater_camera.h"
#include "superion/transport/cdr.h"
#include "superion/transport/image_conversions.h"
#include "superion/transport/participant.h"
#include "superion/transport/reader.h"
#include "superion/transport/stamps.h"
#include "superion/transport/topics.h"
#include "superion/transport/writer.h"

namespace superion::runtime {
namespace {

namespace fs = std::filesystem;
using namespace std::chrono_literals;
using ::testing::HasSubstr;

fs::path temp_dir(const std::string& name) {
  const fs::path p = fs::temp_directory_path() / ("superion_engine_inputs_" + name + "_" + std::to_string(getpid()));
  fs::remove_all(p);
  fs::create_directories(p.parent_path());
  return p;
}

struct Rendered {
  std::vector<cv::Mat> frames;
  std::array<cv::Point2d, 4> corners{};
};

// The simulator's camera 3 m above the target, still: the target in the middle of every frame.
Rendered render_frames(int n) {
  sim::SeabedWorldConfig wc;
  wc.texture_px = 2048;
  const sim::SeabedWorld world(wc);
  sim::UnderwaterCamera camera({}, world);
  const Eigen::Isometry3d T_robot_camera = servo::IbvsConfig::downward_default_mount();
  Eigen::Isometry3d T_world_robot = Eigen::Isometry3d::Identity();
  const Eigen::Vector3d target = world.T_world_target().translation();
  T_world_robot.translation() = Eigen::Vector3d{target.x(), target.y(), wc.depth_m - 3.0} - Eigen::Vector3d{T_robot_camera.translation().x(), T_robot_camera.translation().y(), 0.0};
  Rendered r;
  for (int i = 0; i < n; ++i) {
    const sim::CameraFrame f = camera.render(T_world_robot * T_robot_camera);
    EXPECT_TRUE(f.target_in_view);
    r.frames.push_back(f.image);
    r.corners = f.target_corners;
  }
  return r;
}

// A bag as superion-record writes it: the camera topic, CDR as on the bus, 10 Hz.
void write_camera_bag(const fs::path& folder, const std::vector<cv::Mat>& frames) {
  auto writer = bag::BagWriter::create(folder);
  ASSERT_TRUE(writer) << writer.error();
  ASSERT_TRUE(writer.value()->add_topic({"/superion/auv/camera/image", "sensor_msgs/msg/Image", "cdr", {false, false, false, 2}}));
  const std::int64_t t0 = 1'700'000'000'000'000'000;
  for (std::size_t i = 0; i < frames.size(); ++i) {
    const std::int64_t t = t0 + static_cast<std::int64_t>(i) * 100'000'000;
    auto image = transport::to_image_msg(frames[i], {transport::to_time_msg(t), "camera"}, "bgr8");
    ASSERT_TRUE(image);
    auto cdr = transport::to_cdr(image.value());
    ASSERT_TRUE(cdr);
    ASSERT_TRUE(writer.value()->write({"/superion/auv/camera/image", t + 2'000'000, t, cdr.value()}));
  }
  ASSERT_TRUE(writer.value()->close());
}

// The engine of a configuration, running on its own thread until the object goes.
class RunningEngine {
 public:
  RunningEngine(int domain, const std::string& yaml)
      : participant_(domain, "engine_inputs_test engine"),
        engine_(parse_engine_config(yaml, "test.yaml", SUPERION_SOURCE_DIR), participant_),
        thread_([this] { engine_.run(stop_); }) {}
  ~RunningEngine() {
    stop_ = true;
    thread_.join();
  }

 private:
  std::atomic<bool> stop_{false};
  transport::Participant participant_;
  Engine engine_;
  std::thread thread_;
};

template <class T>
std::optional<T> wait_for(transport::Reader<T>& r, std::chrono::milliseconds timeout,
                          const std::function<bool(const T&)>& ok = [](const T&) { return true; }) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  std::vector<transport::Sample<T>> batch;
  while (std::chrono::steady_clock::now() < deadline) {
    if (!r.wait(100ms)) continue;
    batch.clear();
    r.take(batch);
    for (const auto& s : batch) {
      if (ok(s.data)) return s.data;
    }
  }
  return std::nullopt;
}

class Operator {
 public:
  explicit Operator(transport::Participant& p)
      : commands_(p, transport::topics::kOperatorCommand, transport::Qos::command()),
        acks_(p, transport::topics::kCommandAck, transport::topics::ack_qos()) {}
  std::optional<msg::CommandAck> send(msg::OperatorCommand c) {
    c.command_id = ++id_;
    c.issuer = "engine_inputs_test";
    if (!commands_.wait_for_readers(1, 20s) || !commands_.write(c)) return std::nullopt;
    return wait_for<msg::CommandAck>(acks_, 10s, [&](const msg::CommandAck& a) { return a.command_id == c.command_id; });
  }

 private:
  std::uint64_t id_ = 0;
  transport::Writer<msg::OperatorCommand> commands_;
  transport::Reader<msg::CommandAck> acks_;
};

// Re-runs the engine on the bag, selects the target and engages: the track and IBVS states come
// out; returns through `check` the velocity reader's view.
void rerun_and_servo(int domain, const std::string& interface_yaml, const std::function<void(transport::Participant&)>& check) {
  const fs::path dir = temp_dir("bag" + std::to_string(domain));
  const Rendered r = render_frames(30);
  write_camera_bag(dir, r.frames);
  transport::Participant p(domain, "engine_inputs_test operator");
  transport::Reader<msg::TrackState> track(p, transport::topics::kAuvTrackState, transport::Qos::state(16));
  transport::Reader<msg::IbvsState> ibvs(p, transport::topics::kAuvIbvsState, transport::Qos::state(16));
  Operator op(p);
  RunningEngine engine(domain, "engine: {roles: [auv]}\n"
                               "auv:\n  camera: {source: bag, bag: " + dir.string() + ", topic: rt/superion/auv/camera/image, rate: 1, loop: true}\n"
                               "  preview: {rate_hz: 0}\n  dat: {tracker: opencv-kcf, working_scale: 1.0}\n" + interface_yaml +
                               "  ibvs: {depth: {source: fixed, fixed_depth_m: 3.0}, desired: {size: fraction_of_width, width_fraction: 0.2}}\n");
  double x0 = 1e9, y0 = 1e9, x1 = -1e9, y1 = -1e9;
  for (const auto& c : r.corners) x0 = std::min(x0, c.x), y0 = std::min(y0, c.y), x1 = std::max(x1, c.x), y1 = std::max(y1, c.y);
  msg::OperatorCommand roi;
  roi.kind = msg::CommandKind::select_roi;
  roi.roi = {static_cast<float>(x0), static_cast<float>(y0), static_cast<float>(x1 - x0), static_cast<float>(y1 - y0)};
  std::optional<msg::CommandAck> a;
  for (int i = 0; i < 30 && !(a && a->accepted); ++i) {  // until the first frame came out of the bag
    a = op.send(roi);
    if (!(a && a->accepted)) std::this_thread::sleep_for(200ms);
  }
  ASSERT_TRUE(a && a->accepted) << (a ? a->reason : "no answer");
  msg::OperatorCommand engage;
  engage.kind = msg::CommandKind::engage_servo;
  a = op.send(engage);
  ASSERT_TRUE(a && a->accepted) << (a ? a->reason : "no answer");
  // The recorded frames keep their stamps (2023): the outputs are stamped with them.
  const auto tracked = wait_for<msg::TrackState>(track, 10s, [](const msg::TrackState& s) {
    return s.mode == msg::TrackMode::track && s.header.stamp.sec >= 1'700'000'000 && s.header.stamp.sec < 1'700'000'010;
  });
  ASSERT_TRUE(tracked) << "no tracked frame from the bag";
  EXPECT_EQ(tracked->image_width, 640U);
  const auto servo = wait_for<msg::IbvsState>(ibvs, 10s, [](const msg::IbvsState& s) { return s.engaged && std::isfinite(s.error_norm); });
  ASSERT_TRUE(servo) << "no IBVS step with features";
  check(p);
  fs::remove_all(dir);
}

bool nonzero(const msg::Twist& t) {
  return t.linear.x != 0 || t.linear.y != 0 || t.linear.z != 0 || t.angular.z != 0;
}

TEST(EngineInputs, AnOfflineReRunFromABagGivesTrackIbvsAndVelocity) {
  rerun_and_servo(100, "", [](transport::Participant& p) {
    transport::Reader<msg::TwistStamped> velocity(p, transport::topics::kAuvVelocityCommand, transport::Qos::sensor(16));
    const auto v = wait_for<msg::TwistStamped>(velocity, 10s, [](const msg::TwistStamped& t) { return nonzero(t.twist); });
    ASSERT_TRUE(v) << "no non-zero velocity command";
    EXPECT_EQ(v->header.frame_id, "base_link");
  });
}

TEST(EngineInputs, TheCola2InterfacePublishesBodyVelocityRequests) {
  rerun_and_servo(101, "  vehicle_interface: {kind: cola2, requester: sparus2/superion, priority: 30, disable_axis: [roll, pitch, z]}\n",
                  [](transport::Participant& p) {
                    transport::Reader<msg::BodyVelocityReq> requests(p, transport::topics::kAuvBodyVelocityRequest, transport::Qos::sensor(16));
                    transport::Reader<msg::TwistStamped> twists(p, transport::topics::kAuvVelocityCommand, transport::Qos::sensor(16));
                    const auto r = wait_for<msg::BodyVelocityReq>(requests, 10s, [](const msg::BodyVelocityReq& q) { return nonzero(q.twist); });
                    ASSERT_TRUE(r) << "no non-zero body velocity request";
                    EXPECT_EQ(r->goal.requester, "sparus2/superion");
                    EXPECT_EQ(r->goal.priority, 30U);
                    EXPECT_TRUE(r->disable_axis.roll && r->disable_axis.pitch && r->disable_axis.z);
                    EXPECT_FALSE(r->disable_axis.x || r->disable_axis.y || r->disable_axis.yaw);
                    EXPECT_EQ(r->twist.linear.z, 0.0);  // a disabled axis carries no command
                    EXPECT_FALSE(wait_for(twists, 1s)) << "a cola2 engine must not publish TwistStamped";
                  });
}

// A textureless target (an orange disc on a low-contrast seabed: too few SIFT keypoints for the
// detector) that a textured patch covers for 6 of the bag's frames: the engine accepts it for
// tracking only, and the covered frames go out as MODE_HOLD, with a box, not as MODE_TRACK.
TEST(EngineInputs, ACoveredTexturelessTargetIsPublishedAsHeld) {
  cv::RNG rng(7);
  cv::Mat seabed(480, 640, CV_8UC3);
  rng.fill(seabed, cv::RNG::UNIFORM, cv::Scalar::all(90), cv::Scalar::all(120));
  cv::GaussianBlur(seabed, seabed, {0, 0}, 3.0);
  cv::Mat cover(110, 110, CV_8UC3);
  rng.fill(cover, cv::RNG::UNIFORM, cv::Scalar::all(0), cv::Scalar::all(256));
  cv::GaussianBlur(cover, cover, {0, 0}, 1.5);
  const auto centre = [](int k) { return cv::Point{200 + 3 * k, 220 + k}; };
  std::vector<cv::Mat> frames;
  for (int k = 0; k < 40; ++k) {
    cv::Mat f = seabed.clone();
    cv::circle(f, centre(k), 40, cv::Scalar(30, 130, 230), cv::FILLED, cv::LINE_AA);
    if (k >= 20 && k < 26) cover.copyTo(f(cv::Rect{centre(k) - cv::Point{55, 55}, cover.size()}));
    frames.push_back(f);
  }
  const fs::path dir = temp_dir("hold");
  write_camera_bag(dir, frames);
  transport::Participant p(105, "engine_inputs_test operator");
  transport::Reader<msg::TrackState> track(p, transport::topics::kAuvTrackState, transport::Qos::state(64));
  Operator op(p);
  RunningEngine engine(105, "engine: {roles: [auv]}\n"
                            "auv:\n  camera: {source: bag, bag: " + dir.string() + ", topic: rt/superion/auv/camera/image, rate: 1, loop: true}\n"
                            "  preview: {rate_hz: 0}\n");
  msg::OperatorCommand roi;
  roi.kind = msg::CommandKind::select_roi;
  std::optional<msg::CommandAck> a;
  for (int i = 0; i < 30 && !(a && a->accepted); ++i) {  // on one of the bag's first frames
    const cv::Point c = centre(0);
    roi.roi = {float(c.x - 44), float(c.y - 44), 88.0F, 88.0F};
    a = op.send(roi);
    if (!(a && a->accepted)) std::this_thread::sleep_for(100ms);
  }
  ASSERT_TRUE(a && a->accepted) << (a ? a->reason : "no answer");
  EXPECT_THAT(a->reason, HasSubstr("textureless"));
  const auto held = wait_for<msg::TrackState>(track, 15s, [](const msg::TrackState& s) { return s.mode == msg::TrackMode::hold; });
  ASSERT_TRUE(held) << "no held frame";
  EXPECT_TRUE(std::isfinite(held->box.x) && held->box.width > 40.0F) << held->box.width;
  // The frame stamps are the bag's: the held one is a covered frame's (20..25 of a loop).
  const std::int64_t index = (transport::to_ns(held->header.stamp) - 1'700'000'000'000'000'000) / 100'000'000;
  EXPECT_GE(index, 20);
  EXPECT_LT(index, 26 + 8);
  fs::remove_all(dir);
}

TEST(EngineInputs, ACorruptFrameInAFolderIsReportedAndTheEngineGoesOn) {
  const fs::path dir = temp_dir("folder");
  fs::create_directories(dir);
  const Rendered r = render_frames(3);
  for (std::size_t i = 0; i < r.frames.size(); ++i) cv::imwrite((dir / cv::format("f%zu.png", i)).string(), r.frames[i]);
  std::ofstream(dir / "f1_broken.png") << "not an image";
  transport::Participant p(102, "engine_inputs_test operator");
  transport::Reader<msg::Heartbeat> heartbeat(p, transport::topics::kHeartbeat, transport::Qos::state());
  transport::Reader<msg::Image> republished(p, transport::topics::kAuvImage, transport::Qos::sensor(4));
  RunningEngine engine(102, "engine: {roles: [auv], heartbeat_rate_hz: 5}\nauv:\n  camera: {source: folder, folder: " + dir.string() +
                                ", rate_hz: 20, loop: true}\n");
  const auto hb = wait_for<msg::Heartbeat>(heartbeat, 10s, [](const msg::Heartbeat& h) { return h.last_error.find("f1_broken.png") != std::string::npos; });
  ASSERT_TRUE(hb) << "the corrupt frame was not reported";
  EXPECT_THAT(hb->last_error, HasSubstr("corrupt or unreadable"));
  const auto later = wait_for<msg::Heartbeat>(heartbeat, 5s, [](const msg::Heartbeat& h) {
    for (const auto& pl : h.pipelines) {
      if (pl.name == "camera" && pl.rate_hz > 5) return true;
    }
    return false;
  });
  EXPECT_TRUE(later) << "frames stopped after the corrupt one";
  const auto image = wait_for(republished, 5s);
  ASSERT_TRUE(image) << "the frames read are published for the console and the recorder";
  EXPECT_EQ(image->width, 640U);
  fs::remove_all(dir);
}

TEST(EngineInputs, ACameraThatIsNotThereIsRetriedWithZeroVelocity) {
  transport::Participant p(103, "engine_inputs_test operator");
  transport::Reader<msg::Heartbeat> heartbeat(p, transport::topics::kHeartbeat, transport::Qos::state());
  transport::Reader<msg::TwistStamped> velocity(p, transport::topics::kAuvVelocityCommand, transport::Qos::sensor(64));
  RunningEngine engine(103, "engine: {roles: [auv], heartbeat_rate_hz: 5}\nauv:\n  camera: {source: video, uri: /dev/superion-no-camera, retry_s: 0.2}\n");
  const auto hb = wait_for<msg::Heartbeat>(heartbeat, 10s, [](const msg::Heartbeat& h) { return h.last_error.find("cannot open") != std::string::npos; });
  ASSERT_TRUE(hb) << "the missing camera was not reported";
  EXPECT_THAT(hb->last_error, HasSubstr("/dev/superion-no-camera"));
  EXPECT_THAT(hb->last_error, HasSubstr("retrying"));
  // The watchdog goes on: zero velocity at the control rate, and the engine keeps beating.
  std::vector<transport::Sample<msg::TwistStamped>> v;
  const auto until = std::chrono::steady_clock::now() + 1500ms;
  while (std::chrono::steady_clock::now() < until) {
    velocity.wait(100ms);
    velocity.take(v);
  }
  ASSERT_GE(v.size(), 5U);
  for (const auto& s : v) EXPECT_FALSE(nonzero(s.data.twist));
  const auto seq = hb->seq;
  EXPECT_TRUE(wait_for<msg::Heartbeat>(heartbeat, 5s, [&](const msg::Heartbeat& h) { return h.seq > seq + 2; }));
}

TEST(EngineInputs, TheHrovTakesAPcdFolderAndReportsACloudWithoutPoints) {
  const fs::path dir = temp_dir("clouds");
  fs::create_directories(dir);
  const float nan = std::numeric_limits<float>::quiet_NaN();
  recognition::PcdPoints plane;  // a patch of seabed 2 m below: nothing to recognise, but a cloud
  plane.width = 40;
  plane.height = 30;
  for (std::size_t v = 0; v < plane.height; ++v) {
    for (std::size_t u = 0; u < plane.width; ++u) plane.points.emplace_back(0.02F * static_cast<float>(u), 0.02F * static_cast<float>(v), 2.0F);
  }
  ASSERT_TRUE(recognition::write_pcd(dir / "a.pcd", plane));
  recognition::PcdPoints empty;
  empty.width = 2;
  empty.points = {{nan, nan, nan}, {nan, nan, nan}};
  ASSERT_TRUE(recognition::write_pcd(dir / "b_nan.pcd", empty));
  transport::Participant p(104, "engine_inputs_test operator");
  transport::Reader<msg::Heartbeat> heartbeat(p, transport::topics::kHeartbeat, transport::Qos::state());
  transport::Reader<msg::RecognitionState> state(p, transport::topics::kHrovRecognitionState, transport::Qos::state());
  RunningEngine engine(104, "engine: {roles: [hrov], heartbeat_rate_hz: 5}\nhrov:\n  cloud: {source: folder, folder: " + dir.string() +
                                ", rate_hz: 5, loop: true, publish: false}\n  models_dir: models\n");
  const auto hb = wait_for<msg::Heartbeat>(heartbeat, 20s, [](const msg::Heartbeat& h) { return h.last_error.find("b_nan.pcd") != std::string::npos; });
  ASSERT_TRUE(hb) << "the cloud without points was not reported";
  EXPECT_THAT(hb->last_error, HasSubstr("no finite point"));
  EXPECT_TRUE(wait_for(state, 10s)) << "no recognition state from the folder's clouds";
  fs::remove_all(dir);
}

TEST(EngineInputs, ABadInputKeyIsAStartUpErrorNamingIt) {
  const auto error_of = [](const std::string& yaml) {
    try {
      parse_engine_config(yaml, "t.yaml", SUPERION_SOURCE_DIR);
    } catch (const std::invalid_argument& e) {
      return std::string{e.what()};
    }
    return std::string{};
  };
  EXPECT_THAT(error_of("auv: {camera: {source: bag, bag: /nonexistent/bag}}\n"), HasSubstr("auv.camera.bag: '/nonexistent/bag' is not a bag folder"));
  EXPECT_THAT(error_of("auv: {camera: {source: stereo}}\n"), HasSubstr("auv.camera.source: 'stereo' is not one of dds, bag, folder, video"));
  EXPECT_THAT(error_of("hrov: {cloud: {source: stereo, folder: models}}\n"), HasSubstr("hrov.cloud.calibration: is required"));
  EXPECT_THAT(error_of("hrov: {cloud: {source: stereo, folder: models, calibration: x.yaml, stereo: {num_disparities: 20}}}\n"),
              HasSubstr("hrov.cloud.stereo.num_disparities"));
  EXPECT_THAT(error_of("auv: {camera: {source: bag, bag: models, rate: -2}}\n"), HasSubstr("auv.camera.rate"));
  EXPECT_THAT(error_of("auv: {vehicle_interface: mavlink}\n"), HasSubstr("auv.vehicle_interface: 'mavlink' is not twist or cola2"));
  EXPECT_THAT(error_of("auv: {vehicle_interface: {kind: cola2, disable_axis: [surge]}}\n"), HasSubstr("'surge' is not one of x, y, z"));
  const EngineConfig c = parse_engine_config("auv: {vehicle_interface: cola2}\n", "t.yaml", SUPERION_SOURCE_DIR);
  EXPECT_EQ(c.auv_config.velocity_topic, transport::topics::kAuvBodyVelocityRequest);
}

}  // namespace
}  // namespace superion::runtime
