name: titan_kinematic_plus_z
description: Titan DLS lambda = 3.5, EE +Z at 4 cm/s, kinematic slave (no servo lag), master under JVLC; titan_dls_plus_z like for like
seed_reference: "6.2, Fig 6.24"
# The seed's Fig 6.24 is a kinematic simulation with lambda 3.5; titan_dls_plus_z is the same
# motion on the deployment's lagged (hydraulic) sim driver. slave_driver makes the slave station
# run the kinematic driver on any deployment.
time_step_s: 0.01
trajectory:
  - {velocity_m_s: [0.0, 0.0, 0.04], duration_s: 5.0}
constraint: jvlc
slave_driver: kinematic
slave_ik: {method: dls, damping: 3.5}
