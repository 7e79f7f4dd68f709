name: obstacle_plus_y
description: obstacle avoidance (8 in sphere at the armrest), EE +Y at 5 cm/s
seed_reference: "6.1.2, Fig 6.11-6.13"
time_step_s: 0.01
trajectory:
  - {velocity_m_s: [0.0, 0.05, 0.0], duration_s: 5.0}
constraint: obstacle
