name: obstacle_plus_y
description: obstacle avoidance (8 in sphere at the armrest), EE +Y at 5 cm/s
seed_reference: "6.1.2, Fig 6.11-6.13"
time_step_s: 0.01
# ASSUMPTION (no start pose or obstacle centre in the seed; both obstacle runs start from the same
# pose with the same sphere, as one arm at one armrest): chosen with the obstacle centre
# (config/master/wam_constraints.yaml) by tools/ch6_start_search.py over 4672 start/centre pairs,
# judged on both runs together by the seed's Fig 6.8-6.13: the avoiding point starts 14 mm inside
# the sphere, the distance rises to the threshold and is held there to the end in both runs (203.2
# mm), the error starts higher (18.7 mm) and decays to zero; extended Jacobian 0.055 while active.
# The seed's "shoulder pitch does not exceed 15 deg" is not met with it (21.4 deg at most): no pair
# of the search meets both (docs/results.md).
#   tools/ch6_start_search.py --scenario config/scenarios/obstacle_plus_z.yaml \
#     --scenario config/scenarios/obstacle_plus_y.yaml --grid q1=-20:20:20 --grid q2=5:20:5 \
#     --grid q3=-20:20:20 --grid q4=60:120:60 --centre-depth 2:14:6 --centre-directions 40
master_initial_deg: [-20, 20, 0, 60, 0, 45, 0]
# ASSUMPTION (the seed gives no Titan start): one Titan start for every chapter 6 run, chosen by
# tools/ch6_slave_start_search.py over all 13 of them: feasible in every one (within reach, no
# joint at a limit), and of those the lowest largest Titan error of the four kinematic Titan runs
# (0.51 mm offline). titan.yaml's initial pose nears full stretch on JVLC +X (8.2 mm); with the
# wrist pitch at 90 deg JLA -X ends at a joint limit. Per scenario:
#   tools/ch6_slave_start_search.py --scenario config/scenarios/<name>.yaml \
#     --grid j2=45:90:15 --grid j3=-150:-90:15 --grid j4=45:90:15
slave_start_deg: [0, 60, -120, 75, 0, 0]
trajectory:
  - {velocity_m_s: [0.0, 0.05, 0.0], duration_s: 5.0}   # ASSUMPTION: 5 s
constraint: obstacle
