name: jvlc_plus_x
description: joint volume limitation (joint four within 6 in), EE +X at 5 cm/s
seed_reference: "6.1.3, Fig 6.20-6.23"
time_step_s: 0.01
trajectory:
  - {velocity_m_s: [0.05, 0.0, 0.0], duration_s: 3.0}   # joint four reaches its sphere after ~3.2 s (docs/ik_master.md)
constraint: jvlc
