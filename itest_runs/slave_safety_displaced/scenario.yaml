name: demo
description: the default demo, a box-shaped path in front of the operator under JVLC
seed_reference: "chapter 6 (JVLC master, DLS slave as concluded in 6.3)"
time_step_s: 0.01
start_delay_s: 0.5
settle_s: 1.0
trajectory:
  - {velocity_m_s: [0.05, 0.0, 0.0], duration_s: 2.0}
  - {velocity_m_s: [0.0, 0.0, 0.04], duration_s: 2.0}
  - {velocity_m_s: [-0.05, 0.0, 0.0], duration_s: 2.0}
  - {velocity_m_s: [0.0, 0.0, -0.04], duration_s: 2.0}
constraint: jvlc
