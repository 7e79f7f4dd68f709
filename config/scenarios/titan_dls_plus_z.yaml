name: titan_dls_plus_z
description: Titan DLS (damping 3.5), EE +Z at 4 cm/s, master under JVLC
seed_reference: "6.2, Fig 6.24"
time_step_s: 0.01
# The master starts at wam.yaml's initial pose (these runs are about the Titan's IK, 6.2; the
# JVLC scenarios' start would bend the master path, which the loopback tracking tests check).
trajectory:
  - {velocity_m_s: [0.0, 0.0, 0.04], duration_s: 5.0}
constraint: jvlc
slave_ik: {method: dls, damping: 3.5}
