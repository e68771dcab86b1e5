name: fuzz-base
description: every section, for mutation
max_sim_time_s: 8
limits:
  max_velocity_rad_s: [4, 4, 4, 4, 4, 4]
  max_acceleration_rad_s2: 30
planner:
  lookahead: 100
  interpolation_period_s: 0.001
  planning_period_s: 0.02
  buffer_samples: 50
  filter_taps: 4
path:
  rough_period_s: 0.002
  ik_seed_rad: [0, 0, 0, 0, 0, 0]
  pieces:
    - kind: line
      start_mm: [93.59, 214.0, -63.34]
      end_mm: [98.09, 55.47, -537.7]
      orientation: [[-0.8979, 0.0653, 0.4354], [-0.2155, 0.7972, -0.5640], [-0.3839, -0.6002, -0.7017]]
      speed_mm_s: 1250
    - kind: arc
      middle_mm: [161.6, 3.531, -407.3]
      end_mm: [245.8, 17.6, -270.1]
      speed_mm_s: 800
      profile: s_type
      accel_mm_s2: 10000
      jerk_mm_s3: 500000
events:
  - {at_s: 0.4, override: 0.1}
  - {at_s: 2.0, stop: true}
  - {at_s: 2.5, resume: true}
drive: {use_velocity_offset: true, max_missed_frames: 3, following_error_window_rad: 0.06}
bus: {output_delay_cycles: 1, jitter_probability: 0.01, lost_cycles: [100, 200], seed: 7}
faults:
  - {at_s: 0.5, block_joint: 3}
  - {at_s: 0.6, lose_frames_s: 0.01}
thresholds: {max_joint_error_rad: 0.001, max_vel_ratio: 1.0, expected_fault: following_error}
render: {enabled: true, frame_times_s: [0, 0.5], width: 640, height: 360}
