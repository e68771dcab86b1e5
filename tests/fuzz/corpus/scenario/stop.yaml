# A stop command without resume: the run ends at rest on the path.
description: |
  Section 5.2's arc with a stop command at 0.3 s: the robot brakes on the path and stays there.
path:
  paper_case: 5.2-arc
planner:
  filter_taps: 50
events:
  - {at_s: 0.3, stop: true}
thresholds:
  max_joint_error_rad: 0.0048     # 1.5 x V_max (1 - k_vff) / Kp: the cruise lag at 4 rad/s, +50 %
  max_vel_ratio: 1.0
  max_acc_ratio: 1.0
  max_duration_s: 0.8
