# expect: key 'slave_driver': value 'hydraulic' is unknown (expected sim or kinematic)
name: bad_scenario
description: a scenario with one defect (see the first line)
seed_reference: "none"
time_step_s: 0.01
start_delay_s: 0.5
settle_s: 1.0
trajectory:
  - {velocity_m_s: [0.05, 0.0, 0.0], duration_s: 2.0}
  - {velocity_m_s: [0.0, 0.0, 0.04], duration_s: 1.0}
constraint: jvlc
slave_driver: hydraulic
