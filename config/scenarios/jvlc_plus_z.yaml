name: jvlc_plus_z
description: joint volume limitation (joint four within 6 in), EE +Z at 5 cm/s
seed_reference: "6.1.3, Fig 6.15-6.19"
time_step_s: 0.01
# The seed (6.1.3): "the initial shoulder pitch angle is zero", and joint four's position there
# is the sphere's centre. ASSUMPTION for the rest: shoulder roll 60, elbow 120, gimbal (0, 45, 0)
# deg, chosen (teleop-master-offline sweep) so that joint four reaches its 6 in sphere during the
# run (about 2 s for +Z, 3.5 s for +X) and the extended Jacobian is the least singular found on
# the sphere (smallest singular value about 0.02; every q2 = 0 start tried gave <= 0.02).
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
