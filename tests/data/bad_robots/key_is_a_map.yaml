# expect: key_is_a_map.yaml:5:52: key 'dh[1]': has a key that is not a plain name (expected one of: frame, a, alpha, d, theta_offset, joint)
name: planar
dh:
  - {frame: "1", a: 0.5, alpha: 0, d: 0, joint: 1}
  - {frame: "2", a: 0.5, alpha: 0, d: 0, joint: 2, {a: 1}: 2}
joints:
  - {name: j1, position_min_deg: -90, position_max_deg: 90, velocity_max_deg_s: 30}
  - {name: j2, position_min_deg: -90, position_max_deg: 90, velocity_max_deg_s: 30}
initial_deg: [0, 0]
