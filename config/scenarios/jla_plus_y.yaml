name: jla_plus_y
description: joint-limit avoidance, shoulder pitch held at -30 deg, EE +Y at 5 cm/s
seed_reference: "6.1.1, Fig 6.2-6.4"
time_step_s: 0.01
# ASSUMPTION (the seed gives no start pose, only that no joint but the constrained one reaches a
# limit): base yaw -45, shoulder pitch -20, shoulder roll -45, elbow 60, gimbal (0, 45, 0) deg.
# Chosen by sweeping start poses (teleop-master-offline) for one where +Y drives the shoulder
# pitch down to the -30 deg lock mid-run (after about 2 s, as the seed's Fig 6.4 shows it reached
# during the run) and the extended Jacobian stays well conditioned once locked (smallest singular
# value >= 0.05; at q1 = q3 = 0 it is 0 and the error cannot recover). With Table 3.1's signs
# +Y drives q2 negative from this pose.
master_initial_deg: [-45, -20, -45, 60, 0, 45, 0]
trajectory:
  - {velocity_m_s: [0.0, 0.05, 0.0], duration_s: 5.0}   # ASSUMPTION: 5 s (the seed gives no duration)
constraint: joint_limit
