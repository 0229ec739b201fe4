#pragma once
// The engine's configuration: which roles run, where their inputs come from, and the parameters
// of the algorithms. Loaded from YAML and validated at start: an unknown key or a value out of
// range is an error that names the key (std::invalid_argument). docs/engine.md lists every key.
#include <array>
#include <chrono>
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "superion/drivers/stereo.h"
#include "superion/recognition/recognizer_config.h"
#include "superion/servo/ibvs_config.h"
#include "superion/vision/target_tracker.h"

namespace superion::runtime {

// Where a pipeline's sensor data comes from. dds: a topic (a driver process, superion-sim or
// superion-replay publishes it). video (AUV): an OpenCV VideoCapture device number, file or URL.
// folder: images (AUV) or .pcd/.ply files (H-ROV) in name order at rate_hz. stereo (H-ROV): a
// folder with left/ and right/ images, or two devices (uri, right_uri), with a calibration file.
// bag: a recorded bag's topic, at `rate` times the recorded speed (0: as fast as the pipeline
// takes them, none dropped), for an offline re-run.
struct InputConfig {
  std::string source = "dds";   // dds | video | folder | stereo | bag
  std::string topic;            // dds: the topic read; other sources: the topic the engine publishes them on
  std::string uri;              // video; stereo: the left camera
  std::string right_uri;        // stereo from two devices: the right camera
  std::filesystem::path folder; // folder; stereo from a folder (left/, right/)
  std::filesystem::path calibration;  // stereo: OpenCV FileStorage (K1, D1, K2, D2, R, T or P1, P2, Q)
  drivers::StereoMatcherConfig stereo;
  std::filesystem::path bag;    // bag: the bag folder
  std::string bag_topic;        // bag: the recorded topic (ROS or DDS name); default: topic
  double rate = 1.0;            // bag: speed factor; 0 = as fast as possible
  double rate_hz = 10.0;        // folder, stereo (and video files)
  bool loop = false;            // folder, stereo folder, bag
  bool publish = true;          // non-dds sources: publish what is read on `topic` (for the console and the recorder)
  double retry_s = 1.0;         // video/stereo devices: reopen a camera that is gone this often

  static InputConfig dds(std::string topic_name) {
    InputConfig c;
    c.topic = std::move(topic_name);
    return c;
  }
};

// How the velocity command reaches the vehicle: a stamped twist (geometry_msgs/TwistStamped), or
// a COLA2 body velocity request (superion_msgs/BodyVelocityReq) with a requester and priority.
struct VehicleInterfaceConfig {
  std::string kind = "twist";   // twist | cola2
  std::string requester = "superion-engine/ibvs";
  std::uint32_t priority = 10;  // COLA2's normal priority
  // Axes this request leaves to the vehicle's own controllers (cola2): default roll and pitch,
  // which IBVS never commands on a Sparus II-like vehicle.
  std::array<bool, 6> disable_axis{false, false, false, true, true, false};  // x y z roll pitch yaw
};

struct AuvConfig {
  InputConfig camera = InputConfig::dds("rt/superion/auv/camera/image");
  std::string altitude_topic = "rt/superion/auv/altitude";
  std::string navigation_topic = "rt/superion/auv/navigation";
  std::string velocity_topic = "rt/superion/auv/cmd_vel";  // cola2 default: rt/superion/auv/controller/body_velocity_req
  VehicleInterfaceConfig vehicle_interface;
  double control_rate_hz = 10.0;     // watchdog: at least this many commands per second; a tracked frame commands at once
  double max_frame_age_s = 0.5;      // watchdog: no fresh frame this long -> zero velocity
  double max_altitude_age_s = 2.0;   // an older altitude is not used for depth
  double frame_buffer_s = 5.0;       // frames kept for an ROI drawn on a past frame
  double preview_rate_hz = 5.0;      // JPEG preview for the console (0: off)
  int preview_width_px = 320;
  int preview_jpeg_quality = 70;
  vision::TargetTrackerConfig dat;
  servo::IbvsConfig ibvs;
};

struct HrovConfig {
  InputConfig cloud = InputConfig::dds("rt/superion/hrov/cloud");
  std::string navigation_topic = "rt/superion/hrov/navigation";
  std::filesystem::path models_dir = "models";
  std::string model = "amphora";
  std::string world_frame = "world";
  recognition::RecognizerConfig recognition;
};

struct EngineConfig {
  std::string name = "superion-engine";
  bool auv = false;
  bool hrov = false;
  double heartbeat_rate_hz = 1.0;
  // SCHED_FIFO priority of the engine's threads, DDS's receive threads included (1..99; 0: the
  // normal scheduler). superion-engine applies it before it creates its participant. On a
  // vehicle's computer it keeps a busy logger or compiler from delaying a velocity command; it
  // needs CAP_SYS_NICE (a refusal is logged and the engine runs on at normal priority).
  int realtime_priority = 0;
  // Keep the engine's memory resident and reused: mlockall (current and future pages) and a
  // malloc that neither trims the heap nor maps large blocks of their own, so that a frame's
  // buffers are warm pages instead of fresh ones to fault in (docs/engine.md, "Latency": a lower
  // p90 outside DAT in most runs, not in all). Memory freed stays with the process. Needs
  // CAP_IPC_LOCK or a large RLIMIT_MEMLOCK (a refusal is logged and the engine runs on).
  bool lock_memory = false;
  // CPUs the engine runs on (all of its threads, DDS's included; superion-engine applies it before
  // it creates any); empty: wherever the kernel puts them. Put the engine and its camera's driver
  // on the same core(s): on the 2-vCPU development machine a frame handed from the driver to the
  // engine across virtual CPUs was late by one or two steps of ~3 ms in stretches of many frames,
  // and with both on one CPU the p99 frame -> command was within 10 ms in every run
  // (docs/engine.md, "Latency"). Each id in [0, 1023]; one the machine does not have is refused at
  // start.
  std::vector<int> cpu_affinity;
  // Operator presence: a console that announces itself (superion-console's heartbeat) and engaged
  // servoing is supervised; when it is silent this long, servoing is disengaged (zero velocity).
  // 0: off. Scripts that send commands without a heartbeat are not supervised.
  double operator_timeout_s = 2.0;
  // Commands applied per issuer and second (a burst of as many is allowed); more are dropped and
  // reported. An e-stop is never limited.
  double max_commands_per_s = 50.0;
  AuvConfig auv_config;
  HrovConfig hrov_config;
  void validate() const;  // throws std::invalid_argument naming the key
};

// source names the file in error messages. Relative paths in the YAML are taken relative to
// base_dir (the YAML file's folder).
EngineConfig parse_engine_config(const std::string& yaml_text, const std::string& source,
                                 const std::filesystem::path& base_dir = ".");
EngineConfig load_engine_config(const std::filesystem::path& file);

}  // namespace superion::runtime
