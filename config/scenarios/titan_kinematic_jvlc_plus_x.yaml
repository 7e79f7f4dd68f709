name: titan_kinematic_jvlc_plus_x
description: Titan DLS lambda = 3.5, kinematic slave (no servo lag), master as jvlc_plus_x (EE +X at 5 cm/s under JVLC)
seed_reference: "6.1.3, Fig 6.22 (the Titan's path of the +X run; its error very small)"
# jvlc_plus_x's master with the seed's Titan simulation (kinematic, lambda 3.5), for the Titan's
# path and error like for like; jvlc_plus_x itself runs the deployment's lagged sim driver.
time_step_s: 0.01
master_initial_deg: [0, 0, -120, 60, 0, 30, 0]   # ASSUMPTION: jvlc_plus_x's start (its search)
# ASSUMPTION (the seed gives no Titan start): one Titan start for every chapter 6 run, chosen by
# tools/ch6_slave_start_search.py over all 13 of them: feasible in every one (within reach, no
# joint at a limit), and of those the lowest largest Titan error of the four kinematic Titan runs
# (0.51 mm offline). titan.yaml's initial pose nears full stretch on JVLC +X (8.2 mm); with the
# wrist pitch at 90 deg JLA -X ends at a joint limit. Per scenario:
#   tools/ch6_slave_start_search.py --scenario config/scenarios/<name>.yaml \
#     --grid j2=45:90:15 --grid j3=-150:-90:15 --grid j4=45:90:15
slave_start_deg: [0, 60, -120, 75, 0, 0]
trajectory:
  - {velocity_m_s: [0.05, 0.0, 0.0], duration_s: 6.0}
constraint: jvlc
slave_driver: kinematic
slave_ik: {method: dls, damping: 3.5}
