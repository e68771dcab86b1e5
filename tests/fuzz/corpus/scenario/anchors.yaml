limits: &l {max_velocity_rad_s: 4, max_acceleration_rad_s2: 30}
path: {paper_case: 5.2-arc-slow}
render: {enabled: false}
description: !!str >
  folded
  text
