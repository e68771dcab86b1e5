# Section 5.2 of the paper: the arc path at 0.8 m/s, rough-interpolated every 2 ms, converted by
# inverse kinematics, tracked by the six simulated EtherCAT drives.
description: |
  Section 5.2, arc through [98.09, 55.47, -537.7], [161.6, 3.531, -407.3], [245.8, 17.6, -270.1]
  mm at 0.8 m/s with the paper's fixed orientation, 2 ms rough interpolation, look-ahead 100.
path:
  paper_case: 5.2-arc
planner:
  lookahead: 100
  filter_taps: 50
thresholds:
  max_joint_error_rad: 0.001      # the paper: within 0.001 rad
  max_cartesian_error_mm: 0.3     # the paper: about 0.6 mm; this harness tracks within 0.06 mm
  max_vel_ratio: 1.0
  max_acc_ratio: 1.0
  max_duration_s: 1.0
