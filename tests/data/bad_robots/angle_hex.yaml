# expect: key 'dh[1].alpha': value '0x10' is not an angle
name: planar
dh:
  - {frame: "1", a: 0.5, alpha: 0, d: 0, joint: 1}
  - {frame: "2", a: 0.5, alpha: 0x10, d: 0, joint: 2}
joints:
  - {name: j1, position_min_deg: -90, position_max_deg: 90, velocity_max_deg_s: 30}
  - {name: j2, position_min_deg: -90, position_max_deg: 90, velocity_max_deg_s: 30}
initial_deg: [0, 0]
