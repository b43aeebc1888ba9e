# Simulator defaults, written out: the CMU autonomous exploration development
# environment's sensor and vehicle (DESIGN.md §4). These equal the built-in
# defaults; pass with --config to make a run's parameters explicit.
lidar:
  preset: cmu_sim            # 16 channels over ±15°, 360 azimuth samples, 5 Hz
  min_range_m: 0.1
  max_range_m: 15.0          # the OTO paper caps range at 15 m
  range_noise_sigma_m: 0.008
  sensor_height_m: 0.75
vehicle:
  max_speed_mps: 2.0
  max_accel_mps2: 2.5
  max_yaw_rate_dps: 90.0
  turn_in_place_heading_error_rad: 0.6   # CMU: ~0.1 rad with pre-smoothed paths
  full_speed_heading_error_rad: 0.2
  body:
    footprint_radius_m: 0.3  # CMU vehicle: 0.6 x 0.6 m
    height_m: 1.0
    max_step_m: 0.25         # climbed; taller is an obstacle (the body starts here)
    max_slope_deg: 20.0
sim:
  vehicle_rate_hz: 50.0
  planning_period_s: 1.0
  time_cap_s: 7200.0
  stuck_timeout_s: 60.0
ground_truth:
  voxel_m: 0.5               # CMU explored-volume voxels
  ground_cell_m: 0.25
  pose_spacing_m: 1.0
