# jvlc_plus_z with a slave IK override that only the slave station reads and refuses (damping
# must be >= 0): the slave station exits 1 at start-up while master and mapper start normally
# (tests/integration, StartupFailure).
name: bad_slave_ik
description: jvlc_plus_z with an invalid slave_ik damping (integration test)
seed_reference: "6.1.3"
time_step_s: 0.01
trajectory:
  - {velocity_m_s: [0.0, 0.0, 0.05], duration_s: 5.0}
constraint: jvlc
slave_ik: {method: dls, damping: -1.0}
