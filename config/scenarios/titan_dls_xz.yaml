name: titan_dls_xz
description: Titan DLS (damping 3.5), EE in the X-Z plane, +Z and -X at 4 cm/s, master under JVLC
seed_reference: "6.2, Fig 6.25"
time_step_s: 0.01
# ASSUMPTION: the JVLC scenarios' start pose (config/scenarios/jvlc_plus_z.yaml).
master_initial_deg: [0, 0, 60, 120, 0, 45, 0]
trajectory:
  - {velocity_m_s: [-0.04, 0.0, 0.04], duration_s: 5.0}
constraint: jvlc
slave_ik: {method: dls, damping: 3.5}
