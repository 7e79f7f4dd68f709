name: titan_kinematic_lambda35
description: Titan DLS lambda = 3.5 (the seed's 3.5 read as lambda, eqs 4.10-4.11), kinematic slave (no servo lag), master as jvlc_plus_z
seed_reference: "6.1.3, Fig 6.17-6.18 (Titan max error 0.5 mm); 6.2 (damping 3.5)"
# The seed's Titan error comes from a kinematic simulation, so the slave's servo lag is left out:
# slave_driver below makes the slave station run the kinematic driver with any deployment
# (teleop-launch passes the scenario to it); local_kinematic.yaml says the same.
time_step_s: 0.01
master_initial_deg: [0, 0, 60, 120, 0, 45, 0]
# ASSUMPTION (the seed gives no Titan start): one Titan start for every chapter 6 run, chosen by
# tools/ch6_slave_start_search.py over all 13 of them: feasible in every one (within reach, no
# joint at a limit), and of those the lowest largest Titan error of the four kinematic Titan runs
# (0.51 mm offline). titan.yaml's initial pose nears full stretch on JVLC +X (8.2 mm); with the
# wrist pitch at 90 deg JLA -X ends at a joint limit. Per scenario:
#   tools/ch6_slave_start_search.py --scenario config/scenarios/<name>.yaml \
#     --grid j2=45:90:15 --grid j3=-150:-90:15 --grid j4=45:90:15
slave_start_deg: [0, 60, -120, 75, 0, 0]
trajectory:
  - {velocity_m_s: [0.0, 0.0, 0.05], duration_s: 6.0}
constraint: jvlc
slave_driver: kinematic
slave_ik: {method: dls, damping: 3.5}
