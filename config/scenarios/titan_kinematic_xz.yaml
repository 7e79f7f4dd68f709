name: titan_kinematic_xz
description: Titan DLS lambda = 3.5, EE +Z and -X at 4 cm/s, kinematic slave (no servo lag), master under JVLC; titan_dls_xz like for like
seed_reference: "6.2, Fig 6.25"
# As titan_kinematic_plus_z: the seed's kinematic simulation, lambda 3.5; titan_dls_xz is the
# same motion on the lagged sim driver.
time_step_s: 0.01
trajectory:
  - {velocity_m_s: [-0.04, 0.0, 0.04], duration_s: 5.0}
constraint: jvlc
slave_driver: kinematic
slave_ik: {method: dls, damping: 3.5}
