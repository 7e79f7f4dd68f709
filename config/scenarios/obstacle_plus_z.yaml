name: obstacle_plus_z
description: obstacle avoidance (8 in sphere at the armrest), EE +Z at 4 cm/s
seed_reference: "6.1.2, Fig 6.8-6.10"
time_step_s: 0.01
# ASSUMPTION (no start pose in the seed; both obstacle runs start from the same one, as one arm
# at one armrest): base yaw 20, shoulder pitch 25, shoulder roll 20, elbow 90, gimbal (0, 45, 0)
# deg. The seed's runs start with the avoiding point inside the sphere (Fig 6.10); here it starts
# 35 mm inside (|d_o| = 0.168 m of 0.2032), the shoulder pitch 10 deg past the 15 deg the obstacle
# allows, and q2 != 0 keeps q1 and q3 apart (the extended Jacobian's smallest singular value
# stays above 0.06 while the row is active; at q2 = 0 it is 0).
master_initial_deg: [20, 25, 20, 90, 0, 45, 0]
# ASSUMPTION (the seed gives no Titan start): one Titan start for every chapter 6 run, chosen by
# tools/ch6_slave_start_search.py over the four kinematic Titan runs (feasible in all four, the
# largest Titan error of the four lowest: 0.50 mm offline; titan.yaml's initial pose nears full
# stretch on JVLC +X, 8.2 mm; with the shoulder at 75 deg the X-Z run ends at its 95 deg limit):
#   tools/ch6_slave_start_search.py --scenario config/scenarios/titan_kinematic_jvlc_plus_x.yaml \
#     --grid j2=45:90:15 --grid j3=-150:-90:15 --grid j4=45:90:15   (and the other three)
slave_start_deg: [0, 60, -120, 90, 0, 0]
trajectory:
  - {velocity_m_s: [0.0, 0.0, 0.04], duration_s: 5.0}   # ASSUMPTION: 5 s
constraint: obstacle
