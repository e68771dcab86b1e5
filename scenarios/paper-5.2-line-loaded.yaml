# Section 5.2 of the paper: the line path at 1.25 m/s, rough-interpolated every 2 ms and converted to
# joint positions by inverse kinematics, tracked by the six simulated EtherCAT drives.
description: |
  Section 5.2, line [93.59, 214, -63.34] -> [98.09, 55.47, -537.7] mm at 1.25 m/s with the fixed
  orientation R of the paper, 2 ms rough interpolation, look-ahead 100, 1 ms interpolation, S-filter.
# The twin of paper-5.2-line.yaml on the loaded arm: reducers, friction, the 5 kg payload. The drive frame
# errors are the drives' lag as on the bench (the loops carry the load); the arm after the reducers
# is what differs.
plant:
  preset: loaded
path:
  paper_case: 5.2-line
planner:
  blend: paper          # the paper's constant-speed parabola, as its experiments (docs/planner.md)
  lookahead: 100
  filter_taps: 50
thresholds:
  max_joint_error_rad: 0.0048     # 1.5 x V_max (1 - k_vff) / Kp: the cruise lag at 4 rad/s, +50 %
  max_cartesian_error_mm: 1.5   # 1.5 x 1250 mm/s x 0.8 ms: the lag at the tool speed, +50 %
  max_vel_ratio: 1.0
  max_acc_ratio: 1.0
  max_duration_s: 1.2
