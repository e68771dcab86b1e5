# Section 5.2 of the paper: the line path at 1.25 m/s, rough-interpolated every 2 ms and converted to
# joint positions by inverse kinematics, tracked by the six simulated EtherCAT drives.
description: |
  Section 5.2, line [93.59, 214, -63.34] -> [98.09, 55.47, -537.7] mm at 1.25 m/s with the fixed
  orientation R of the paper, 2 ms rough interpolation, look-ahead 100, 1 ms interpolation, S-filter.
path:
  paper_case: 5.2-line
planner:
  lookahead: 100
  filter_taps: 50
thresholds:
  max_joint_error_rad: 0.001      # the paper: within 0.001 rad
  max_cartesian_error_mm: 0.3     # the paper: about 1 mm; this harness tracks within 0.08 mm
  max_vel_ratio: 1.0
  max_acc_ratio: 1.0
  max_duration_s: 1.2
