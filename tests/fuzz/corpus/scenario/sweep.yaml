name: swept
path:
  paper_case: 4.3-arc
sweep:
  planner.filter_taps: [0, 20, 50]
  limits.max_acceleration_rad_s2: [20, 30]
