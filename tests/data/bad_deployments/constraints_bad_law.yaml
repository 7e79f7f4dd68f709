# expect: key 'law': value 'newton' is unknown (expected transpose or dls)
law: newton
alpha: 1.0
position_gain: 300.0
orientation_gain: 60.0
substeps: 10
damping: 0.05
constraint_weight: 10.0
velocity_limit_scale: 1.0
position_tolerance: 0.001
orientation_tolerance: 0.01

joint_limit:
  enabled: false
  joint_index: 1
  side: lower
  limit_deg: -30.0
  threshold_deg: 0.0
  activation_margin_deg: 0.0
  release_margin_deg: 0.5
  gain: 1500.0

obstacle:
  enabled: false
  centre_base: [-0.12, 0.0, 0.42]
  radius: 0.2032
  line_frame: 3
  point_distance: 0.45
  activation_margin: 0.0
  release_margin: 0.005
  gain: 1.0e5

joint_volume:
  enabled: false
  frame: 3
  radius: 0.1524
  activation_margin: 0.0
  release_margin: 0.005
  gain: 1.0e5
