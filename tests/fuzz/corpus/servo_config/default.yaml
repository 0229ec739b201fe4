# The default scenario of superion-eval servo, written out: every key with its default value.
# (superion-eval servo with no --scenario runs exactly this.) Format: docs/servo.md.
name: default
seed: 1
control_rate_hz: 10
physics_rate_hz: 200
initial_offset_fraction: [0.3, 0.3]   # target centre 30% of the image right of and below centre
current_m_s: [0.0707, 0.0707, 0.0]    # world north, east, down: 0.1 m/s towards north-east
vehicle:
  lag_time_constant_s: {surge: 1.0, sway: 1.5, heave: 1.0, roll: 0.5, pitch: 0.5, yaw: 0.8}
  initial_altitude_m: 4.0
  initial_yaw_deg: 20
  seabed_depth_m: 20
target: {width_m: 0.8, height_m: 0.6}
noise: {pixel_sigma_px: 1.0, dropout_probability: 0.02, altimeter_sigma_m: 0.0}
convergence: {threshold_px: 2.0, settle_time_s: 5.0, timeout_s: 60, stop_when_converged: true}
ibvs:
  camera: {fx_px: 500, fy_px: 500, cx_px: 320, cy_px: 240, width_px: 640, height_px: 480}
  camera_mount: {translation_m: [0.6, 0.0, 0.2], rpy_deg: [0, 0, 90]}   # looking down
  dofs: [surge, sway, heave, yaw]
  depth: {source: altimeter, fixed_depth_m: 3.0, min_depth_m: 0.1, max_depth_m: 100}
  interaction: mean
  pseudo_inverse: {method: threshold, min_singular_value_ratio: 1.0e-6, damping: 0.0}
  pid:
    surge: {kp: 1.0, ki: 0.25, kd: 0.8, integral_limit: 0.25, integral_max_error_rate: 0.03, integral_zone: 0,
            derivative_filter_time_constant_s: 0.5, saturation: 0.3, max_acceleration: 0}
    sway: {kp: 1.0, ki: 0.25, kd: 0.8, integral_limit: 0.25, integral_max_error_rate: 0.03, integral_zone: 0,
           derivative_filter_time_constant_s: 0.5, saturation: 0.3, max_acceleration: 0}
    heave: {kp: 0.5, ki: 0.05, kd: 0.1, integral_limit: 0.25, integral_max_error_rate: 0.03, integral_zone: 0,
            derivative_filter_time_constant_s: 0.5, saturation: 0.3, max_acceleration: 0}
    roll: {kp: 0.6, ki: 0.1, kd: 0.2, integral_limit: 0.1, integral_max_error_rate: 0.03, integral_zone: 0,
           derivative_filter_time_constant_s: 0.5, saturation: 0.3, max_acceleration: 0}
    pitch: {kp: 0.6, ki: 0.1, kd: 0.2, integral_limit: 0.1, integral_max_error_rate: 0.03, integral_zone: 0,
            derivative_filter_time_constant_s: 0.5, saturation: 0.3, max_acceleration: 0}
    yaw: {kp: 0.6, ki: 0.1, kd: 0.2, integral_limit: 0.1, integral_max_error_rate: 0.03, integral_zone: 0,
          derivative_filter_time_constant_s: 0.5, saturation: 0.3, max_acceleration: 0}
  desired: {size: fraction_of_width, width_fraction: 0.25, centre_x_fraction: 0.5, centre_y_fraction: 0.5}
  appearance: {enter_threshold_px: 31.6, exit_threshold_px: 40, min_dwell_s: 1.0, min_interval_s: 10}
  safety: {max_feature_age_s: 0.5, lost_timeout_s: 1.0, max_condition_number: 10000, min_quad_area_px2: 25}
