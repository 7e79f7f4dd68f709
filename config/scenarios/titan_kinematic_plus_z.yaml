name: titan_kinematic_plus_z
description: Titan DLS lambda = 3.5, EE +Z at 4 cm/s, kinematic slave (no servo lag), master under JVLC; titan_dls_plus_z like for like
seed_reference: "6.2, Fig 6.24"
# The seed's Fig 6.24 is a kinematic simulation with lambda 3.5; titan_dls_plus_z is the same
# motion on the deployment's lagged (hydraulic) sim driver. slave_driver makes the slave station
# run the kinematic driver on any deployment.
time_step_s: 0.01
# ASSUMPTION (the seed gives no Titan start): one Titan start for every chapter 6 run, chosen by
# tools/ch6_slave_start_search.py over all 13 of them: feasible in every one (within reach, no
# joint at a limit), and of those the lowest largest Titan error of the four kinematic Titan runs
# (0.51 mm offline). titan.yaml's initial pose nears full stretch on JVLC +X (8.2 mm); with the
# wrist pitch at 90 deg JLA -X ends at a joint limit. Per scenario:
#   tools/ch6_slave_start_search.py --scenario config/scenarios/<name>.yaml \
#     --grid j2=45:90:15 --grid j3=-150:-90:15 --grid j4=45:90:15
slave_start_deg: [0, 60, -120, 75, 0, 0]
trajectory:
  - {velocity_m_s: [0.0, 0.0, 0.04], duration_s: 5.0}
constraint: jvlc
slave_driver: kinematic
slave_ik: {method: dls, damping: 3.5}
