path:
  joints: {csv: ../examples/paper-5.2-line.csv}
planner: {lookahead: auto, corner_tolerance_rad: 0.001}
