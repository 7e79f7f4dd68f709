name: titan_dls_xz
description: Titan DLS (damping 3.5), EE in the X-Z plane, +Z and -X at 4 cm/s, master under JVLC
seed_reference: "6.2, Fig 6.25"
time_step_s: 0.01
# ASSUMPTION (no start pose in the seed): the master's start by tools/ch6_start_search.py, the
# best of 275 q2 = 0 starts (6 feasible): joint four reaches its sphere at 2.9 s of 5 with the
# extended Jacobian at 0.066 (wam.yaml's initial pose: 0.000 there, q1 and q3 coaxial, and the
# master fell 65 mm behind its line); WAM error 7.6 mm at most, 0.6 mm at the end:
#   tools/ch6_start_search.py --scenario config/scenarios/titan_kinematic_xz.yaml \
#     --grid q3=-150:150:30 --grid q4=30:150:30 --grid q6=0:60:15
master_initial_deg: [0, 0, 60, 90, 0, 45, 0]
# ASSUMPTION (the seed gives no Titan start): one Titan start for every chapter 6 run, chosen by
# tools/ch6_slave_start_search.py over all 13 of them: feasible in every one (within reach, no
# joint at a limit), and of those the lowest largest Titan error of the four kinematic Titan runs
# (0.51 mm offline). titan.yaml's initial pose nears full stretch on JVLC +X (8.2 mm); with the
# wrist pitch at 90 deg JLA -X ends at a joint limit. Per scenario:
#   tools/ch6_slave_start_search.py --scenario config/scenarios/<name>.yaml \
#     --grid j2=45:90:15 --grid j3=-150:-90:15 --grid j4=45:90:15
slave_start_deg: [0, 60, -120, 75, 0, 0]
trajectory:
  - {velocity_m_s: [-0.04, 0.0, 0.04], duration_s: 5.0}
constraint: jvlc
slave_ik: {method: dls, damping: 3.5}
