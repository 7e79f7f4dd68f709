name: obstacle_plus_z
description: obstacle avoidance (8 in sphere at the armrest), EE +Z at 4 cm/s
seed_reference: "6.1.2, Fig 6.8-6.10"
time_step_s: 0.01
trajectory:
  - {velocity_m_s: [0.0, 0.0, 0.04], duration_s: 5.0}
constraint: obstacle
