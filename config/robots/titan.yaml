# Schilling Titan II slave arm (6-DOF, hydraulic).
# Geometry: D-H table 3.2 of the seed, standard D-H (eq 3.1), rows in table order.
# Frames 1, 2 and 5' are fixed frames (no joint). Table 3.2 prints theta2 on row 3: it is theta3.
# At q = 0 the arm is outstretched along +x: EE at (1.997, 0, 0.079) m, the 2 m reach of the text.
name: titan
dh:
  - {frame: "1'", a: 0.0,     alpha: 0,     d: 0.19482, theta_offset: 0,     joint: 1}
  - {frame: "1",  a: 0.1216,  alpha: pi/2,  d: 0.0,     theta_offset: 0}
  - {frame: "2'", a: 0.843,   alpha: pi/2,  d: 0.0,     theta_offset: 0,     joint: 2}
  - {frame: "2",  a: 0.0,     alpha: -pi/2, d: 0.11557, theta_offset: 0}
  - {frame: "3",  a: 0.4826,  alpha: 0,     d: 0.0,     theta_offset: 0,     joint: 3}
  - {frame: "4",  a: 0.13335, alpha: -pi/2, d: 0.0,     theta_offset: 0,     joint: 4}
  - {frame: "5'", a: 0.0,     alpha: 0,     d: 0.0,     theta_offset: -pi/2}
  - {frame: "5",  a: 0.0,     alpha: -pi/2, d: 0.0,     theta_offset: 0,     joint: 5}
  - {frame: "6",  a: 0.0,     alpha: 0,     d: 0.4168,  theta_offset: 0,     joint: 6}

# Joint limits and velocities. ASSUMPTION: the seed gives none for the Titan. Ranges are
# plausible for a Titan II class arm (azimuth +-120 deg, pitch joints about 120-135 deg of travel,
# wrist yaw +-105 deg, continuous-looking wrist roll limited to +-180 deg) expressed around this
# table's zero; velocities are typical of a hydraulic arm under load.
# Accelerations: ASSUMPTION, the seed gives none. A Titan-class arm lifts about 100 kg at its 2 m
# reach; with payload the azimuth and shoulder see some 400-600 kg m^2, and the torque left above
# the rated gravity load (~1000 N m) gives about 2 rad/s^2: 120 deg/s^2, full speed in 1/3 s. The
# elbow carries less (150); the wrist joints move far less mass (240, roll 360: full speed in
# 0.25 s). The slave station bounds every set-point by these (docs/safety.md, "Acceleration");
# a real cell measures them with its payload and lowers them where the arm shakes.
joints:
  - {name: azimuth_yaw,    position_min_deg: -120, position_max_deg: 120, velocity_max_deg_s: 40, acceleration_max_deg_s2: 120}
  - {name: shoulder_pitch, position_min_deg: -30,  position_max_deg: 95,  velocity_max_deg_s: 40, acceleration_max_deg_s2: 120}
  - {name: elbow_pitch,    position_min_deg: -150, position_max_deg: 10,  velocity_max_deg_s: 45, acceleration_max_deg_s2: 150}
  - {name: wrist_pitch,    position_min_deg: -110, position_max_deg: 110, velocity_max_deg_s: 60, acceleration_max_deg_s2: 240}
  - {name: wrist_yaw,      position_min_deg: -105, position_max_deg: 105, velocity_max_deg_s: 60, acceleration_max_deg_s2: 240}
  - {name: wrist_roll,     position_min_deg: -180, position_max_deg: 180, velocity_max_deg_s: 90, acceleration_max_deg_s2: 360}

# ASSUMPTION: a working pose away from every singularity (elbow bent 90 deg, wrist level, wrist
# yaw far from +-90 deg), EE at about 1.69 m reach and 0.37 m height, leaving some 30 cm of reach
# in every direction for the master's motions (at 30/-60/30 deg a +X line ran out of reach).
initial_deg: [0, 45, -90, 45, 0, 0]
