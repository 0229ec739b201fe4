# The engine on the simulated world (superion-sim): both roles in one process, inputs from the bus.
engine:
  name: superion-engine-sim
  roles: [auv, hrov]
auv:
  camera: {source: dds, topic: rt/superion/auv/camera/image}
  control_rate_hz: 10
  max_frame_age_s: 0.5
  preview: {rate_hz: 5, width_px: 320, jpeg_quality: 70}
  dat:
    tracker: kcf             # our HOG+Lab KCF with scale estimation; here the servo settles closer than with bacf (docs/vision.md)
    rotation: true           # the down-looking camera sees the vehicle's yaw as the target's turn: the corners turn with it
    small_turn_deg: 0        # every turn as estimated: the servo holds the heading (DAT's default, 15, lets a few degrees go)
    phog_loss_threshold: 0.8
    working_scale: 1.0       # the simulated target is small at 3 m: SIFT on the full frame
  ibvs:
    desired:
      size: fraction_of_width
      width_fraction: 0.2    # about the target's size from the start altitude
hrov:
  cloud: {source: dds, topic: rt/superion/hrov/cloud}
  models_dir: ../models
  model: amphora
