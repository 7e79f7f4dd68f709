name: titan_kinematic_lambda35
description: Titan DLS lambda = 3.5 (the seed's 3.5 read as lambda, eqs 4.10-4.11), kinematic slave (no servo lag), master as jvlc_plus_z
seed_reference: "6.1.3, Fig 6.17-6.18 (Titan max error 0.5 mm); 6.2 (damping 3.5)"
# The seed's Titan error comes from a kinematic simulation, so the slave's servo lag is left out:
# slave_driver below makes the slave station run the kinematic driver with any deployment
# (teleop-launch passes the scenario to it); local_kinematic.yaml says the same.
time_step_s: 0.01
master_initial_deg: [0, 0, 60, 120, 0, 45, 0]
trajectory:
  - {velocity_m_s: [0.0, 0.0, 0.05], duration_s: 6.0}
constraint: jvlc
slave_driver: kinematic
slave_ik: {method: dls, damping: 3.5}
