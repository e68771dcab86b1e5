name: inline
path:
  joints:
    positions: [[0, 0, 0, 0, 0, 0], [0.1, 0.2, 0, 0, 0, 0], [0.2, 0.2, 0.1, 0, 0, 0]]
    times_s: [0, 0.5, 1]
events:
  - {at_s: 0.0, stop: true}
  - {at_s: 0.0005, resume: true}
