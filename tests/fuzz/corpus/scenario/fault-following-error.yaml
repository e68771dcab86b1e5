# Fault case: joint 2 is blocked (a collision) at 0.3 s; its drive must trip on following error
# (0x8611) and the system end in a controlled stop.
description: |
  Section 5.2's line; at 0.3 s joint 2 is blocked. Expected: following-error fault on axis 2,
  quick stop of every drive, the run ends at rest.
path:
  paper_case: 5.2-line
planner:
  filter_taps: 50
faults:
  - {at_s: 0.3, block_joint: 2}
thresholds:
  expected_fault: following_error
  max_duration_s: 3.0
