# expect: key_is_a_list.yaml:10:3: has a key that is not a plain name (expected one of: name, dh, joints, initial_deg)
name: planar
dh:
  - {frame: "1", a: 0.5, alpha: 0, d: 0, joint: 1}
  - {frame: "2", a: 0.5, alpha: 0, d: 0, joint: 2}
joints:
  - {name: j1, position_min_deg: -90, position_max_deg: 90, velocity_max_deg_s: 30}
  - {name: j2, position_min_deg: -90, position_max_deg: 90, velocity_max_deg_s: 30}
initial_deg: [0, 0]
? [a, b]
: 1
