T_robot_sensor: [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1]
max_consecutive_failures: 5
preprocess:
  min_range_m: 0.2
  max_range_m: 6
  voxel_size_m: 0.01
  outlier_neighbours: 8
  outlier_stddev_multiplier: 1
  max_voxels: 300000
  min_points: 30
seabed:
  distance_threshold_m: 0.015
  max_tilt_deg: 15
  ransac_iterations: 200
  ransac_sample_points: 3000
  min_inlier_fraction: 0.3
  seed: 1
slices:
  slice_height_m: 0.1
  slice_step_m: 0.05
  min_points_per_slice: 60
  max_slices: 400
detection:
  object_min_height_m: 0.02
  cluster_tolerance_m: 0.015
  min_cluster_points: 15
  max_cluster_extent_factor: 1.3
  candidate_merge_factor: 0.3
  candidate_cell_factor: 0
  max_candidates: 8
  yaw_seeds: 12
  coarse_model_points: 200
  coarse_first_round_iterations: 4
  coarse_survivors: 12
  fine_model_points: 1500
  refined_hypotheses: 3
  refine_stop_inlier_ratio: 0.9
  retry_without_plane_removal: true
  coarse_icp:
    metric: point_to_plane
    max_iterations: 10
    initial_correspondence_distance_m: 0.08
    final_correspondence_distance_m: 0.02
    correspondence_distance_decay: 0.75
    schedule_settle_fraction: 0.1
    trim_fraction: 0
    point_weight: 0.3
    translation_tolerance_m: 0.0005
    rotation_tolerance_deg: 0.05
    inlier_distance_m: 0.015
  fine_icp:
    metric: point_to_plane
    max_iterations: 30
    initial_correspondence_distance_m: 0.03
    final_correspondence_distance_m: 0.015
    correspondence_distance_decay: 0.7
    schedule_settle_fraction: 0.1
    trim_fraction: 0
    point_weight: 0.1
    translation_tolerance_m: 0.0001
    rotation_tolerance_deg: 0.01
    inlier_distance_m: 0.01
tracking:
  crop_margin_m: 0.15
  voxel_size_m: 0.01
  model_points: 800
  min_scene_points: 30
  revisit_translation_m: 0.01
  revisit_rotation_deg: 2
  icp:
    metric: point_to_plane
    max_iterations: 20
    initial_correspondence_distance_m: 0.04
    final_correspondence_distance_m: 0.015
    correspondence_distance_decay: 0.7
    schedule_settle_fraction: 0.1
    trim_fraction: 0
    point_weight: 0
    translation_tolerance_m: 0.0001
    rotation_tolerance_deg: 0.01
    inlier_distance_m: 0.01
visibility:
  max_view_angle_deg: 80
  depth_tolerance_m: 0.02
  bin_size_factor: 2.5
acceptance:
  max_fitness_m: 0.009
  min_inlier_ratio: 0.7
