#include "hrov_pipeline.h"

#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <map>

#include "superion/recognition/model_library.h"
#include "superion/recognition/recognizer.h"
#include "sensor_input.h"
#include "superion/transport/cloud_conversions.h"
#include "wire_mapping.h"

namespace superion::runtime {

struct HrovPipeline::Impl {
  EngineContext& ctx;
  const HrovConfig& cfg;
  transport::WaitSet waitset;
  Inbox inbox;
  std::unique_ptr<transport::Reader<msg::PointCloud2>> cloud_reader;  // source dds
  std::unique_ptr<SensorInput<drivers::CloudFrame>> cloud_input;     // folder, stereo, bag
  transport::Reader<msg::VehicleNavigation> nav_reader;
  transport::Writer<msg::RecognitionState> state_writer;
  transport::Writer<msg::PoseStamped> grasp_writer;
  recognition::ModelLibrary library;
  std::unique_ptr<recognition::Recognizer> recognizer;
  std::optional<Eigen::Isometry3d> T_world_robot;
  double nav_received_s = -1e18;
  // Recent poses by pose_seq: a confirmation names the pose the operator saw.
  std::map<std::uint32_t, Eigen::Isometry3d> recent_grasps;
  std::uint32_t confirmed_seq = 0;
  recognition::RecognitionResult last;
  RateMeter cloud_meter;

  static recognition::ModelLibrary load_library(const HrovConfig& c) {
    auto lib = recognition::ModelLibrary::load(c.models_dir);
    if (!lib) throw std::invalid_argument("hrov.models_dir: " + lib.error());
    return std::move(lib).value();
  }

  explicit Impl(EngineContext& c)
      : ctx(c),
        cfg(c.config.hrov_config),
        waitset(c.participant),
        inbox(&waitset),
        nav_reader(c.participant, cfg.navigation_topic, transport::Qos::sensor(4)),
        state_writer(c.participant, transport::topics::kHrovRecognitionState, transport::Qos::state()),
        grasp_writer(c.participant, transport::topics::kHrovGraspPose, transport::Qos::state()),
        library(load_library(cfg)) {
    auto model = library.find(cfg.model);
    if (!model) throw std::invalid_argument("hrov.model: '" + cfg.model + "' is not in the library " + cfg.models_dir.string());
    recognizer = std::make_unique<recognition::Recognizer>(model, cfg.recognition);
    if (cfg.cloud.source == "dds") {
      cloud_reader = std::make_unique<transport::Reader<msg::PointCloud2>>(c.participant, cfg.cloud.topic, transport::Qos::sensor(2));
      waitset.attach(*cloud_reader);
    }
    waitset.attach(nav_reader);
  }
  void start_inputs() {
    if (cfg.cloud.source != "dds") cloud_input = make_cloud_input(ctx, waitset, cfg.cloud);
  }

  void publish_state(std::int64_t stamp_ns) {
    msg::Header h{to_time_msg(stamp_ns), last.world_valid ? cfg.world_frame : std::string{"base_link"}};
    state_writer.write(to_recognition_state(last, h, confirmed_seq != 0 && confirmed_seq == last.pose_seq));
  }

  void handle_commands() {
    while (auto c = inbox.pop()) {
      switch (c->kind) {
        case msg::CommandKind::select_model: {
          auto model = library.find(c->model_id);
          if (!model) {
            std::string ids;
            for (const auto& id : library.ids()) ids += (ids.empty() ? "" : ", ") + id;
            ctx.ack(*c, false, "unknown model '" + c->model_id + "' (library: " + ids + ")");
            break;
          }
          recognizer = std::make_unique<recognition::Recognizer>(model, cfg.recognition);
          recent_grasps.clear();
          confirmed_seq = 0;
          last = {};
          last.model_id = c->model_id;
          publish_state(wall_ns());
          ctx.ack(*c, true, "model " + c->model_id + " selected; detection restarts");
          break;
        }
        case msg::CommandKind::confirm_grasp: {
          const auto it = recent_grasps.find(c->pose_seq);
          if (last.mode == recognition::RecognitionMode::not_detected || it == recent_grasps.end()) {
            ctx.ack(*c, false, c->pose_seq == 0 ? "no pose to confirm"
                                                 : "pose " + std::to_string(c->pose_seq) + " is not a current pose (now " +
                                                       std::to_string(last.pose_seq) + ")");
            break;
          }
          msg::PoseStamped grasp;
          grasp.header = {to_time_msg(wall_ns()), last.world_valid ? cfg.world_frame : std::string{"base_link"}};
          grasp.pose = to_pose_msg(it->second);
          if (Status s = grasp_writer.write(grasp); !s) {
            ctx.ack(*c, false, "grasp pose not published: " + s.message());
            break;
          }
          confirmed_seq = c->pose_seq;
          publish_state(wall_ns());
          ctx.ack(*c, true, "grasp pose " + std::to_string(c->pose_seq) + " released to the manipulator");
          break;
        }
        case msg::CommandKind::reject_grasp:
          confirmed_seq = 0;
          ctx.ack(*c, true, "pose " + std::to_string(c->pose_seq) + " rejected; recognition goes on");
          break;
        default: ctx.ack(*c, false, "not an H-ROV command"); break;
      }
    }
  }

  void on_message(const transport::Sample<msg::PointCloud2>& sample) {
    pcl::PointCloud<pcl::PointXYZ> cloud;
    if (Status s = transport::from_cloud_msg(sample.data, cloud); !s) {
      ctx.report_error("cloud rejected: " + s.message());
      return;
    }
    on_cloud(cloud, to_ns(sample.data.header.stamp) != 0 ? to_ns(sample.data.header.stamp) : wall_ns());
  }

  void on_cloud(const recognition::InputCloud& cloud, std::int64_t stamp) {
    cloud_meter.tick();
    const bool nav_fresh = T_world_robot && wall_s() - nav_received_s < 1.0;
    last = recognizer->process(cloud, nav_fresh ? T_world_robot : std::nullopt);
    if (last.new_pose) {
      recent_grasps[last.pose_seq] = last.world_valid ? last.T_world_grasp : last.T_robot_model * recognizer->model().info().T_model_grasp;
      while (recent_grasps.size() > 64) recent_grasps.erase(recent_grasps.begin());
    }
    if (!last.message.empty() && !last.new_pose) spdlog::debug("recognition: {}", last.message);
    publish_state(stamp);
  }

  void run() {
    std::vector<transport::Sample<msg::PointCloud2>> clouds;
    std::vector<transport::Sample<msg::VehicleNavigation>> navs;
    while (!ctx.stopping) {
      waitset.wait(std::chrono::milliseconds(200));
      handle_commands();
      navs.clear();
      nav_reader.take(navs);
      if (!navs.empty()) {
        T_world_robot = from_pose_msg(navs.back().data.pose);
        nav_received_s = wall_s();
      }
      if (cloud_reader) {
        clouds.clear();
        cloud_reader->take(clouds, 4);
        if (!clouds.empty()) on_message(clouds.back());  // the newest only
      } else if (cloud_input) {
        if (auto f = cloud_input->take()) on_cloud(*f->cloud, f->stamp_ns);
      }
    }
  }
};

HrovPipeline::HrovPipeline(EngineContext& context) : impl_(std::make_unique<Impl>(context)) { impl_->start_inputs(); }
HrovPipeline::~HrovPipeline() = default;
Inbox& HrovPipeline::inbox() { return impl_->inbox; }
void HrovPipeline::run() { impl_->run(); }
float HrovPipeline::cloud_rate() { return impl_->cloud_meter.sample(); }

}  // namespace superion::runtime
