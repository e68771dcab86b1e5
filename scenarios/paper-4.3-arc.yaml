# Section 4.3 of the paper: the arc through three poses with an S-type task-space profile, 202
# points at 2 ms (far beyond the joint limits: up to 12 rad/s), planned with look-ahead 100 at 1 ms.
description: |
  Section 4.3: the arc through the three given poses, 202 IK points sampled every 2 ms, feeds of
  segment length / 2 ms, look-ahead 100, 1 ms interpolation; the planned motion keeps every joint
  within 4 rad/s and 30 rad/s^2 (Figs. 19-21).
path:
  paper_case: 4.3-arc
planner:
  blend: paper          # the paper's constant-speed parabola, as its experiments (docs/planner.md)
  lookahead: 100
  filter_taps: 50
thresholds:
  max_joint_error_rad: 0.0048     # 1.5 x V_max (1 - k_vff) / Kp: the cruise lag at 4 rad/s, +50 %
  max_cartesian_error_mm: 2.0     # 1.5 x 0.8 ms x the preset's peak tool speed on this arc (1.4-1.6 m/s)
  max_vel_ratio: 1.0
  max_acc_ratio: 1.0
  max_duration_s: 1.5
