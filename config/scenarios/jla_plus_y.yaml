name: jla_plus_y
description: joint-limit avoidance, shoulder pitch held at -30 deg, EE +Y at 5 cm/s
seed_reference: "6.1.1, Fig 6.2-6.4"
time_step_s: 0.01
trajectory:
  - {velocity_m_s: [0.0, 0.05, 0.0], duration_s: 5.0}
constraint: joint_limit
