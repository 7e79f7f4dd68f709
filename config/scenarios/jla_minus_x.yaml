name: jla_minus_x
description: joint-limit avoidance, shoulder pitch held at -30 deg, EE -X at 5 cm/s
seed_reference: "6.1.1, Fig 6.5-6.6"
time_step_s: 0.01
# ASSUMPTION (no start pose in the seed): base yaw 0, shoulder pitch -20, shoulder roll 30,
# elbow 60, gimbal (0, 45, 0) deg: -X reaches the -30 deg lock after about 2.4 s and the locked
# arm keeps a well-conditioned extended Jacobian (smallest singular value about 0.09). The old
# symmetric start (q1 = q3 = 0) leaves the locked arm singular in its plane (value 0.0005).
master_initial_deg: [0, -20, 30, 60, 0, 45, 0]
# ASSUMPTION (the seed gives no Titan start): one Titan start for every chapter 6 run, chosen by
# tools/ch6_slave_start_search.py over all 13 of them: feasible in every one (within reach, no
# joint at a limit), and of those the lowest largest Titan error of the four kinematic Titan runs
# (0.51 mm offline). titan.yaml's initial pose nears full stretch on JVLC +X (8.2 mm); with the
# wrist pitch at 90 deg JLA -X ends at a joint limit. Per scenario:
#   tools/ch6_slave_start_search.py --scenario config/scenarios/<name>.yaml \
#     --grid j2=45:90:15 --grid j3=-150:-90:15 --grid j4=45:90:15
slave_start_deg: [0, 60, -120, 75, 0, 0]
trajectory:
  - {velocity_m_s: [-0.05, 0.0, 0.0], duration_s: 5.0}  # ASSUMPTION: 5 s
constraint: joint_limit
