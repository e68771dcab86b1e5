# Section 5.2's slow run of the arc: the same points at a 10 ms rough-interpolation period.
description: |
  Section 5.2, arc path with the rough interpolation period at 10 ms. The paper: joint errors
  within [-0.0004, 0.0003] rad, tool error below 0.06 mm.
path:
  paper_case: 5.2-arc-slow
planner:
  lookahead: 100
  filter_taps: 50
thresholds:
  max_joint_error_rad: 0.0004
  max_cartesian_error_mm: 0.06
  max_vel_ratio: 1.0
  max_acc_ratio: 1.0
  max_duration_s: 2.5
