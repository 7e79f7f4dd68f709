name: jvlc_plus_x
description: joint volume limitation (joint four within 6 in), EE +X at 5 cm/s
seed_reference: "6.1.3, Fig 6.20-6.23"
time_step_s: 0.01
# The seed (6.1.3): "the initial shoulder pitch angle is zero", and joint four's position there
# is the sphere's centre. ASSUMPTION for the rest, chosen by the start-pose search
#   tools/ch6_start_search.py --scenario config/scenarios/jvlc_plus_x.yaml \
#     --grid "q3=-150:150:30" --grid "q4=30:150:30" --grid "q6=0:60:15"
# (275 starts, q2 = 0; docs/results.md "Start poses"): joint four reaches its 6 in sphere mid-run
# (3.7 s of 6), the start and the extended Jacobian on the sphere are not singular (smallest
# singular values 0.108 and 0.076; the former start, (0, 0, 60, 120, 0, 45, 0), had 0.015 on the
# sphere and its error rose to 36.5 mm), and the error has the seed's shape: it rises (5.2 mm) and
# is caught up once the constraint acts (0.2 mm at the end).
master_initial_deg: [0, 0, -120, 60, 0, 30, 0]
# ASSUMPTION (the seed gives no Titan start): one Titan start for every chapter 6 run, chosen by
# tools/ch6_slave_start_search.py over all 13 of them: feasible in every one (within reach, no
# joint at a limit), and of those the lowest largest Titan error of the four kinematic Titan runs
# (0.51 mm offline). titan.yaml's initial pose nears full stretch on JVLC +X (8.2 mm); with the
# wrist pitch at 90 deg JLA -X ends at a joint limit. Per scenario:
#   tools/ch6_slave_start_search.py --scenario config/scenarios/<name>.yaml \
#     --grid j2=45:90:15 --grid j3=-150:-90:15 --grid j4=45:90:15
slave_start_deg: [0, 60, -120, 75, 0, 0]
trajectory:
  - {velocity_m_s: [0.05, 0.0, 0.0], duration_s: 6.0}   # ASSUMPTION: 6 s
constraint: jvlc
