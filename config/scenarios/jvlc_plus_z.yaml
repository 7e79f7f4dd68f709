name: jvlc_plus_z
description: joint volume limitation (joint four within 6 in), EE +Z at 5 cm/s
seed_reference: "6.1.3, Fig 6.15-6.19"
time_step_s: 0.01
# The seed (6.1.3): "the initial shoulder pitch angle is zero", and joint four's position there
# is the sphere's centre. ASSUMPTION for the rest: shoulder roll 60, elbow 120, gimbal (0, 45, 0)
# deg. tools/ch6_start_search.py finds no start that meets the seed's criteria (docs/results.md):
# none keeps the extended Jacobian on the sphere above 0.05, with the files' gains or any of 55
# gain / speed-cap combinations; this one reaches the sphere mid-run (2.08 s of 6) at 0.020:
#   tools/ch6_start_search.py --scenario config/scenarios/jvlc_plus_z.yaml \
#     --grid q3=-150:150:30 --grid q4=30:150:30 --grid q6=0:60:15 --set position_gain=100,300,1000 \
#     --set orientation_gain=20,60,200 --set joint_volume.gain=1e4,1e5,1e6 --set max_ee_speed=0.15,0.3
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
  - {velocity_m_s: [0.0, 0.0, 0.05], duration_s: 6.0}   # ASSUMPTION: 6 s
constraint: jvlc
