# Section 4.3 with real-time velocity tuning: reduced to 1/10 at 400 ms, then increased ten times
# (back to the original feed) at 1500 ms (Figs. 22-24).
description: |
  Section 4.3's arc with velocity tuning: feed override 0.1 at 0.4 s, then x10 (override 1) at
  1.5 s. The planner answers at its next sample; the commands reach the drives after the
  samples already in buffer 3.
path:
  paper_case: 4.3-arc
planner:
  blend: paper          # the paper's constant-speed parabola, as its experiments (docs/planner.md)
  lookahead: 100
  filter_taps: 50
events:
  - {at_s: 0.4, override: 0.1}
  - {at_s: 1.5, override: 1}
thresholds:
  max_joint_error_rad: 0.0048     # 1.5 x V_max (1 - k_vff) / Kp: the cruise lag at 4 rad/s, +50 %
  max_cartesian_error_mm: 2.0     # 1.5 x 0.8 ms x the preset's peak tool speed on this arc (1.4-1.6 m/s)
  max_vel_ratio: 1.0
  max_acc_ratio: 1.0
  max_duration_s: 3.0
