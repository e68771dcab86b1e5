# Feed hold and cycle start: a stop command on the fast line, then a resume to the same end.
description: |
  Section 5.2's line with a stop command at 0.3 s (brake on the path to rest as soon as the limits
  allow) and a resume at 0.8 s from where it stopped.
path:
  paper_case: 5.2-line
planner:
  filter_taps: 50
events:
  - {at_s: 0.3, stop: true}
  - {at_s: 0.8, resume: true}
thresholds:
  max_joint_error_rad: 0.0048     # 1.5 x V_max (1 - k_vff) / Kp: the cruise lag at 4 rad/s, +50 %
  max_cartesian_error_mm: 1.5   # 1.5 x 1250 mm/s x 0.8 ms: the lag at the tool speed, +50 %
  max_vel_ratio: 1.0
  max_acc_ratio: 1.0
  max_duration_s: 2.0
