# Section 5.2's slow run of the arc: the same points at a 10 ms rough-interpolation period.
description: |
  Section 5.2, arc path with the rough interpolation period at 10 ms. The paper: joint errors
  within [-0.0004, 0.0003] rad, tool error below 0.06 mm.
# The twin of paper-5.2-arc-slow.yaml on the loaded arm: reducers, friction, the 5 kg payload. The drive frame
# errors are the drives' lag as on the bench (the loops carry the load); the arm after the reducers
# is what differs.
plant:
  preset: loaded
path:
  paper_case: 5.2-arc-slow
planner:
  blend: paper          # the paper's constant-speed parabola, as its experiments (docs/planner.md)
  lookahead: 100
  filter_taps: 50
thresholds:
  max_joint_error_rad: 0.0048     # 1.5 x V_max (1 - k_vff) / Kp: the cruise lag at 4 rad/s, +50 %
  max_cartesian_error_mm: 0.192   # 1.5 x 160 mm/s x 0.8 ms: the lag at the tool speed, +50 %
  max_vel_ratio: 1.0
  max_acc_ratio: 1.0
  max_duration_s: 2.5
