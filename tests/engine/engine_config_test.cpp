// The engine's configuration is validated at start: unknown keys and out-of-range values are
// errors that name the key; the shipped configurations load.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "superion/runtime/cpu_affinity.h"
#include "superion/runtime/engine_config.h"

#include <sched.h>

#include <thread>
#include <vector>

namespace superion::runtime {
namespace {

using ::testing::HasSubstr;

std::string error_of(const std::string& yaml) {
  try {
    parse_engine_config(yaml, "test.yaml", SUPERION_SOURCE_DIR);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

TEST(EngineConfig, TheSimulationConfigurationLoads) {
  const EngineConfig c = load_engine_config(std::string{SUPERION_SOURCE_DIR} + "/config/sim.yaml");
  EXPECT_TRUE(c.auv);
  EXPECT_TRUE(c.hrov);
  EXPECT_EQ(c.auv_config.dat.tracker, "kcf");
  EXPECT_TRUE(c.auv_config.dat.trackers.kcf.rotation.enabled);  // the down-looking camera
  EXPECT_EQ(c.auv_config.dat.trackers.kcf.rotation.small_turn_deg, 0.0);  // the heading
  EXPECT_DOUBLE_EQ(c.auv_config.ibvs.desired.width_fraction, 0.2);
  EXPECT_EQ(c.hrov_config.model, "amphora");
}

TEST(EngineConfig, RolesDefaultToTheSectionsPresent) {
  const EngineConfig c = parse_engine_config("auv: {control_rate_hz: 5}\n", "t", SUPERION_SOURCE_DIR);
  EXPECT_TRUE(c.auv);
  EXPECT_FALSE(c.hrov);
  EXPECT_DOUBLE_EQ(c.auv_config.control_rate_hz, 5);
}

TEST(EngineConfig, AnUnknownKeyIsAnErrorThatNamesIt) {
  EXPECT_THAT(error_of("auv: {control_rate: 5}\n"), HasSubstr("auv.control_rate: unknown key"));
  EXPECT_THAT(error_of("engine: {roles: [auv]}\nauv: {camera: {sorce: dds}}\n"), HasSubstr("auv.camera.sorce"));
  EXPECT_THAT(error_of("hovr: {}\n"), HasSubstr("hovr: unknown key"));
  EXPECT_THAT(error_of("auv: {ibvs: {pid: {surge: {kpp: 1}}}}\n"), HasSubstr("kpp"));
}

TEST(EngineConfig, OutOfRangeValuesNameTheKey) {
  EXPECT_THAT(error_of("auv: {control_rate_hz: -1}\n"), HasSubstr("auv.control_rate_hz"));
  EXPECT_THAT(error_of("auv: {dat: {phog_loss_threshold: 7}}\n"), HasSubstr("auv.dat.phog_loss_threshold"));
  EXPECT_THAT(error_of("auv: {dat: {phog_rescale_factor: 3}}\n"), HasSubstr("auv.dat.phog_rescale_factor"));
  EXPECT_THAT(error_of("auv: {dat: {hold_frames: -1}}\n"), HasSubstr("auv.dat.hold_frames"));
  EXPECT_THAT(error_of("auv: {dat: {colour_min_ratio: 0}}\n"), HasSubstr("auv.dat.colour_min_ratio"));
  EXPECT_THAT(error_of("auv: {dat: {colour_search: maybe}}\n"), HasSubstr("auv.dat.colour_search"));
  EXPECT_THAT(error_of("auv: {camera: {source: usb}}\n"), HasSubstr("auv.camera.source"));
  EXPECT_THAT(error_of("auv: {camera: {source: folder, folder: /nonexistent/frames}}\n"), HasSubstr("auv.camera.folder: '/nonexistent/frames' is not a folder"));
  EXPECT_THAT(error_of("auv: {preview: {jpeg_quality: 0}}\n"), HasSubstr("auv.preview.jpeg_quality"));
  EXPECT_THAT(error_of("engine: {roles: [boat]}\n"), HasSubstr("engine.roles"));
  EXPECT_THAT(error_of("engine: {}\n"), HasSubstr("at least one of auv, hrov"));
  EXPECT_THAT(error_of("auv: [1, 2\n"), HasSubstr("not valid YAML"));
}

TEST(EngineConfig, TheRotationFilterIsOnlyForOurKcf) {
  // On by default, small turns taken in part; off when asked.
  const EngineConfig plain = parse_engine_config("auv: {dat: {tracker: kcf}}\n", "t", SUPERION_SOURCE_DIR);
  EXPECT_TRUE(plain.auv_config.dat.trackers.kcf.rotation.enabled);
  EXPECT_EQ(plain.auv_config.dat.trackers.kcf.rotation.small_turn_deg, 15.0);
  const EngineConfig off = parse_engine_config("auv: {dat: {tracker: kcf, rotation: false}}\n", "t", SUPERION_SOURCE_DIR);
  EXPECT_FALSE(off.auv_config.dat.trackers.kcf.rotation.enabled);
  EXPECT_FALSE(off.auv_config.dat.trackers.bacf.rotation.enabled);
  // Another tracker by default: nothing to estimate it, no error.
  EXPECT_NO_THROW(parse_engine_config("auv: {dat: {tracker: struck}}\n", "t", SUPERION_SOURCE_DIR));
  const EngineConfig on = parse_engine_config("auv: {dat: {tracker: bacf, rotation: true}}\n", "t", SUPERION_SOURCE_DIR);
  EXPECT_TRUE(on.auv_config.dat.trackers.kcf.rotation.enabled);
  EXPECT_TRUE(on.auv_config.dat.trackers.bacf.rotation.enabled);
  EXPECT_THAT(error_of("auv: {dat: {tracker: struck, rotation: true}}\n"), HasSubstr("auv.dat.rotation"));
  EXPECT_THAT(error_of("auv: {dat: {rotation: often}}\n"), HasSubstr("auv.dat.rotation"));
  // Every turn taken (the servo's heading), and the key needs the filter.
  const EngineConfig whole =
      parse_engine_config("auv: {dat: {tracker: bacf, small_turn_deg: 0}}\n", "t", SUPERION_SOURCE_DIR);
  EXPECT_EQ(whole.auv_config.dat.trackers.kcf.rotation.small_turn_deg, 0.0);
  EXPECT_EQ(whole.auv_config.dat.trackers.bacf.rotation.small_turn_deg, 0.0);
  EXPECT_THAT(error_of("auv: {dat: {rotation: false, small_turn_deg: 15}}\n"), HasSubstr("auv.dat.small_turn_deg"));
  EXPECT_THAT(error_of("auv: {dat: {rotation: true, small_turn_deg: 120}}\n"), HasSubstr("small_turn_deg"));
  EXPECT_THAT(error_of("auv: {dat: {rotation: true, small_turn_deg: wide}}\n"), HasSubstr("auv.dat.small_turn_deg"));
}

TEST(EngineConfig, LockMemoryIsOffByDefaultAndABoolean) {
  EXPECT_FALSE(parse_engine_config("auv: {}\n", "t", SUPERION_SOURCE_DIR).lock_memory);
  EXPECT_TRUE(parse_engine_config("engine: {lock_memory: true}\nauv: {}\n", "t", SUPERION_SOURCE_DIR).lock_memory);
  EXPECT_THAT(error_of("engine: {lock_memory: sometimes}\nauv: {}\n"), HasSubstr("engine.lock_memory"));
}

TEST(EngineConfig, TheVehicleExampleLoadsAndItsCalibrationReads) {
  const EngineConfig c = load_engine_config(std::string{SUPERION_SOURCE_DIR} + "/config/vehicle-example.yaml");
  EXPECT_TRUE(c.auv_config.dat.trackers.kcf.rotation.enabled);
  EXPECT_EQ(c.auv_config.dat.trackers.kcf.rotation.small_turn_deg, 0.0);
  EXPECT_EQ(c.auv_config.camera.source, "video");
  EXPECT_EQ(c.auv_config.vehicle_interface.kind, "cola2");
  EXPECT_EQ(c.auv_config.velocity_topic, "rt/superion/auv/controller/body_velocity_req");
  EXPECT_TRUE(c.auv_config.vehicle_interface.disable_axis[3] && c.auv_config.vehicle_interface.disable_axis[4]);
  EXPECT_EQ(c.hrov_config.cloud.source, "stereo");
  EXPECT_EQ(c.hrov_config.cloud.stereo.num_disparities, 128);
  auto calibration = drivers::load_stereo_calibration(c.hrov_config.cloud.calibration);
  ASSERT_TRUE(calibration) << calibration.error();
  EXPECT_TRUE(calibration.value().needs_rectification());
  EXPECT_TRUE(drivers::StereoCloudMaker::create(calibration.value(), c.hrov_config.cloud.stereo));
}

TEST(EngineConfig, CpuAffinityIsAListOfCpuIds) {
  EXPECT_TRUE(parse_engine_config("engine: {roles: [auv]}\nauv: {}\n", "t.yaml", SUPERION_SOURCE_DIR).cpu_affinity.empty());
  const EngineConfig c = parse_engine_config("engine: {roles: [auv], cpu_affinity: [0, 1]}\nauv: {}\n", "t.yaml", SUPERION_SOURCE_DIR);
  EXPECT_EQ(c.cpu_affinity, (std::vector<int>{0, 1}));
  for (const char* bad : {"cpu_affinity: 0", "cpu_affinity: []", "cpu_affinity: [-1]", "cpu_affinity: [1024]", "cpu_affinity: [one]"}) {
    EXPECT_THAT(error_of(std::string{"engine: {roles: [auv], "} + bad + "}\nauv: {}\n"), HasSubstr("engine.cpu_affinity")) << bad;
  }
}

TEST(CpuAffinity, PinsTheCallingThreadAndRefusesACpuTheMachineDoesNotHave) {
  // On a thread of its own: the test process keeps its CPUs.
  std::thread([] {
    ASSERT_TRUE(pin_calling_thread({0}).is_ok());
    cpu_set_t set;
    CPU_ZERO(&set);
    ASSERT_EQ(sched_getaffinity(0, sizeof set, &set), 0);
    EXPECT_EQ(CPU_COUNT(&set), 1);
    EXPECT_TRUE(CPU_ISSET(0, &set));
    std::thread child([] {  // a thread started afterwards inherits the set
      cpu_set_t inherited;
      CPU_ZERO(&inherited);
      ASSERT_EQ(sched_getaffinity(0, sizeof inherited, &inherited), 0);
      EXPECT_EQ(CPU_COUNT(&inherited), 1);
    });
    child.join();
    const Status missing = pin_calling_thread({0, 1000});
    EXPECT_FALSE(missing.is_ok());
    EXPECT_THAT(missing.message(), HasSubstr("CPU 1000 is not on this machine"));
    EXPECT_TRUE(pin_calling_thread({}).is_ok());  // nothing to do
  }).join();
}

}  // namespace
}  // namespace superion::runtime
