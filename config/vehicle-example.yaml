# An example of a real installation (docs/operator-guide.md): the AUV's camera from a device and a
# COLA2 vehicle controller; the H-ROV's clouds from a stereo pair of two devices. Copy it, then set
# the devices, the calibration, the mounts and the intrinsics of your vehicles. It loads as it is
# (tests/engine/engine_config_test.cpp); without the devices the engine reports them and retries.
engine:
  name: superion-engine-vehicle
  roles: [auv, hrov]
  heartbeat_rate_hz: 1
  # On the vehicle's computer (docs/engine.md, "Latency"): SCHED_FIFO threads and resident memory.
  # Both need privileges (CAP_SYS_NICE, CAP_IPC_LOCK); without them the engine logs it and runs on.
  realtime_priority: 20
  lock_memory: true
  # With the camera's driver in another process (camera source dds), pin both to the same core(s),
  # e.g. cpu_affinity: [2, 3] here and `taskset -c 2,3` for the driver. Here the camera is read in
  # the engine itself, so it is left to the kernel.
auv:
  camera: {source: video, uri: "0", retry_s: 1.0, publish: true, topic: rt/superion/auv/camera/image}
  vehicle_interface:
    kind: cola2
    requester: sparus2/superion_ibvs
    priority: 10
    disable_axis: [roll, pitch]
  control_rate_hz: 10
  max_frame_age_s: 0.5
  preview: {rate_hz: 5, width_px: 320, jpeg_quality: 70}
  # Our KCF (HOG + Lab, scale, confidence) with its rotation filter: the down-looking camera sees the
  # vehicle's yaw as the target's turn, and the servo holds the heading on the turned corners
  # (docs/vision.md, "The rotation filter"), every turn as estimated (small_turn_deg: 0; DAT's
  # default, 15, lets a few degrees go, which the heading should not). For a forward-looking camera,
  # leave both keys out.
  dat: {tracker: kcf, rotation: true, small_turn_deg: 0, phog_loss_threshold: 0.8}
  ibvs:
    camera: {fx_px: 500, fy_px: 500, cx_px: 320, cy_px: 240, width_px: 640, height_px: 480}
    camera_mount: {translation_m: [0.6, 0.0, 0.2], rpy_deg: [0, 0, 90]}   # T_robot_camera
    pid: {preset: sea_trial}
hrov:
  cloud:
    source: stereo
    uri: "1"          # left camera
    right_uri: "2"    # right camera
    calibration: stereo-calibration.example.yaml
    rate_hz: 5
    stereo: {num_disparities: 128, block_size: 5, max_depth_m: 6}
  models_dir: ../models
  model: amphora
