# Barrett WAM 4-DOF arm with a 3-DOF gimbal: the 7-DOF master.
# Geometry: D-H table 3.1 of the seed, standard D-H (eq 3.1), rows in table order; the last row
# ("Final") is the EE frame at the centre of the gimbal cylinder. Joint offsets theta4 - pi/2 and
# theta5 - pi/2 as in the table.
name: wam
dh:
  - {frame: "1",     a: 0.0,   alpha: -pi/2, d: 0.0,    theta_offset: 0,     joint: 1}
  - {frame: "2",     a: 0.0,   alpha: pi/2,  d: 0.0,    theta_offset: 0,     joint: 2}
  - {frame: "3",     a: 0.045, alpha: -pi/2, d: 0.55,   theta_offset: 0,     joint: 3}
  - {frame: "4",     a: 0.4,   alpha: -pi/2, d: 0.0,    theta_offset: -pi/2, joint: 4}
  - {frame: "5",     a: 0.0,   alpha: pi/2,  d: 0.1547, theta_offset: -pi/2, joint: 5}
  - {frame: "6",     a: 0.0,   alpha: -pi/2, d: 0.0,    theta_offset: 0,     joint: 6}
  - {frame: "Final", a: 0.0,   alpha: 0,     d: 0.0,    theta_offset: 0,     joint: 7}

# Joint limits and velocities. ASSUMPTION: the seed only says the four arm joints travel up to
# three quarters of a revolution. Ranges follow Barrett's published WAM/gimbal travel, shifted to
# this table's zero; velocity limits are what an operator can comfortably move a back-drivable arm.
# Accelerations: ASSUMPTION, what a hand can impose on the back-drivable arm: each joint's velocity
# limit within 0.1 s (arm 1200 deg/s^2, gimbal 1800). Nothing enforces them on the master today;
# they describe the device for a station or check that needs them.
joints:
  - {name: base_yaw,       position_min_deg: -150, position_max_deg: 150, velocity_max_deg_s: 120, acceleration_max_deg_s2: 1200}
  - {name: shoulder_pitch, position_min_deg: -113, position_max_deg: 113, velocity_max_deg_s: 120, acceleration_max_deg_s2: 1200}
  - {name: shoulder_roll,  position_min_deg: -157, position_max_deg: 157, velocity_max_deg_s: 120, acceleration_max_deg_s2: 1200}
  - {name: elbow,          position_min_deg: -50,  position_max_deg: 180, velocity_max_deg_s: 120, acceleration_max_deg_s2: 1200}
  - {name: gimbal_yaw,     position_min_deg: -170, position_max_deg: 170, velocity_max_deg_s: 180, acceleration_max_deg_s2: 1800}
  - {name: gimbal_pitch,   position_min_deg: -90,  position_max_deg: 90,  velocity_max_deg_s: 180, acceleration_max_deg_s2: 1800}
  - {name: gimbal_roll,    position_min_deg: -170, position_max_deg: 170, velocity_max_deg_s: 180, acceleration_max_deg_s2: 1800}

# ASSUMPTION: shoulder pitch zero (upper arm vertical, as chapter 6.1.3 says), the elbow bent so
# the gimbal sits in front of the operator, and the gimbal pitch at 45 deg: with it at 0, q1/q3
# and q5/q7 are both aligned (smallest singular value 0) and no joint can pitch the EE.
initial_deg: [0, 0, 0, 90, 0, 45, 0]
