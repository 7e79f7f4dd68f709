name: jla_plus_y
description: joint-limit avoidance, shoulder pitch held at -30 deg, EE +Y at 5 cm/s
seed_reference: "6.1.1, Fig 6.2-6.4"
time_step_s: 0.01
# ASSUMPTION (the seed gives no start pose, only that no joint but the constrained one reaches a
# limit), chosen by the start-pose search
#   tools/ch6_start_search.py --scenario config/scenarios/jla_plus_y.yaml --grid "q1=-45:45:45" \
#     --grid "q2=-25:-10:5" --grid "q3=-90:90:45" --grid "q4=30:120:30"
# (240 starts; docs/results.md "Start poses"): +Y drives the shoulder pitch down to the -30 deg
# lock mid-run (3.7 s of 5), the start and the extended Jacobian once locked are well conditioned
# (smallest singular values 0.130 and 0.125), and the error has the seed's shape: it grows while q2
# approaches the lock (10.4 mm) and goes to zero once the lock takes over (0.0 mm at the end). The
# former start, (-45, -20, -45, 60, 0, 45, 0), had 0.045 once locked and its error rose after the
# lock (21.4 mm). With Table 3.1's signs +Y drives q2 negative from this pose.
master_initial_deg: [0, -20, -90, 60, 0, 45, 0]
# ASSUMPTION (the seed gives no Titan start): one Titan start for every chapter 6 run, chosen by
# tools/ch6_slave_start_search.py over all 13 of them: feasible in every one (within reach, no
# joint at a limit), and of those the lowest largest Titan error of the four kinematic Titan runs
# (0.51 mm offline). titan.yaml's initial pose nears full stretch on JVLC +X (8.2 mm); with the
# wrist pitch at 90 deg JLA -X ends at a joint limit. Per scenario:
#   tools/ch6_slave_start_search.py --scenario config/scenarios/<name>.yaml \
#     --grid j2=45:90:15 --grid j3=-150:-90:15 --grid j4=45:90:15
slave_start_deg: [0, 60, -120, 75, 0, 0]
trajectory:
  - {velocity_m_s: [0.0, 0.05, 0.0], duration_s: 5.0}   # ASSUMPTION: 5 s (the seed gives no duration)
constraint: joint_limit
