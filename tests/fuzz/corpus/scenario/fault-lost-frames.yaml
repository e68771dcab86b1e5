# Fault case: the bus loses every frame for 20 ms at 0.3 s, beyond the drives' watchdog (3 missed
# frames); the drives fault (0x8130) and the system ends in a controlled stop.
description: |
  Section 5.2's arc; at 0.3 s the EtherCAT frames are lost for 20 ms. Expected: watchdog fault,
  quick stop, the run ends at rest.
path:
  paper_case: 5.2-arc
planner:
  filter_taps: 50
faults:
  - {at_s: 0.3, lose_frames_s: 0.02}
thresholds:
  expected_fault: watchdog
  max_duration_s: 3.0
