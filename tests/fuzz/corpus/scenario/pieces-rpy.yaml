path:
  rough_period_s: 0.004
  pieces:
    - {kind: line, start_mm: [93.59, 214.0, -63.34], end_mm: [98.09, 55.47, -537.7], rpy_rad: [0.1, 0.2, 0.3], speed_mm_s: 500, profile: trapezoidal, accel_mm_s2: 5000}
plant: {preset: paper-bench, payload_kg: 2}
