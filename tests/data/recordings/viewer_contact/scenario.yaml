name: contact_wall_plus_x
description: the master EE moves +X at 5 cm/s; the slave meets a wall 3 cm ahead of its start and the operator feels it (force feedback)
seed_reference: "none: bilateral teleoperation (docs/bilateral.md), beyond the seed's unilateral system"
time_step_s: 0.01
start_delay_s: 0.5
settle_s: 2.0
# The chapter 6 starts (titan_kinematic_plus_z.yaml says how they were chosen).
slave_start_deg: [0, 60, -120, 75, 0, 0]
trajectory:
  - {velocity_m_s: [0.05, 0.0, 0.0], duration_s: 1.2}
constraint: jvlc
slave_driver: kinematic
# ASSUMPTION: a stiff wall facing the slave's EE, 3 cm ahead of it along +X (the Titan's EE starts at
# x = 1.4159 m with these joints): the path goes 3 cm beyond it.
contact:
  - {point_m: [1.4459, 0.0, 0.0], normal: [-1, 0, 0], stiffness_n_m: 20000, damping_n_s_m: 10}
