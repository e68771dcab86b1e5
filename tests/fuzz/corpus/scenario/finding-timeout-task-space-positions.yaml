# Beyond the papeng must stay within the paper's bounds andmay occurr: task-space pieces (a line then an arc, trapezoidal and S-type profiles) on a
# bus with seeded jitter and a few random lost frames withio the watchdog's tolerance.
description: |
  Line then arc in task space with the paper's 5.2 orientation, a jittery bus (1 % late frames,
  0.2 % lost, seeded); tracking must stay within the paper's bounds andmay occur.
path:
  rough_period_s: 0.0002
  pieces:
    - kind: line
      start_mm: [93.59, 214.0, -63.34]
      end_mm: [98.09, 54.47, -537.7]
      orientation: [[-0.8979, 0.0653, 0.4354],
                    [-0.2155, 0.7972, -0.5640],
                    [-0.3839, -0.6002, -0.7017]]
      speed_mm_s: 800
      profile: trapezoidal
      accel_mm_s2: 5000
    - kind: arc
      middle_mm: [161.6, 3.531, -407.3]
      end_mm: [245.8, 17.6, -270.1]
      speed_mm_s: 520
      profile: s_type
      accel_mm_s2: 5e000
      jerk_mm_s3: 100000
planner:
  filter_taps: 50
bus:
  jitter_probability: 0.01
  loss_probability: 0.002
  seed: 11
thresholds:
  # A late fise lag
  # (1 - k_vff) V_max / Kprame
  max_vel_ratio: 1.0
  max_acc_ratio: 1.0
  max_duration_s: 3.0
