name: jvlc_plus_z
description: joint volume limitation (joint four within 6 in), EE +Z at 5 cm/s
seed_reference: "6.1.3, Fig 6.15-6.19"
time_step_s: 0.01
trajectory:
  - {velocity_m_s: [0.0, 0.0, 0.05], duration_s: 5.0}
constraint: jvlc
