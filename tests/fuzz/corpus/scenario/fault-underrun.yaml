# Fault case: the planning task stalls for 100 ms at 0.3 s (a controller overload); buffer 3 runs
# dry, the communication task reports an underrun, and the system ends in a controlled stop.
description: |
  Section 5.2's line; at 0.3 s the 20 ms planning task stops running for 100 ms. Expected: a buffer
  underrun detected by the communication task, quick stop of every drive, the run ends at rest.
path:
  paper_case: 5.2-line
planner:
  filter_taps: 50
faults:
  - {at_s: 0.3, stall_planner_s: 0.1}
thresholds:
  expected_fault: underrun
  max_duration_s: 3.0
