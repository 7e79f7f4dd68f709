name: jla_minus_x
description: joint-limit avoidance, shoulder pitch held at -30 deg, EE -X at 5 cm/s
seed_reference: "6.1.1, Fig 6.5-6.6"
time_step_s: 0.01
trajectory:
  - {velocity_m_s: [-0.05, 0.0, 0.0], duration_s: 8.0}   # the shoulder pitch reaches -30 deg after ~5.5 s
constraint: joint_limit
