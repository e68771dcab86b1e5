path:
  joints: {csv: in.csv}
limits: {max_velocity_rad_s: 2, max_acceleration_rad_s2: [10, 10, 10, 10, 10, 10]}
