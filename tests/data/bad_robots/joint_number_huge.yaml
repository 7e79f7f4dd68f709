# expect: key 'dh[1].joint': value '99999999999999999999999' is out of range (expected an integer in [1, 12])
name: planar
dh:
  - {frame: "1", a: 0.5, alpha: 0, d: 0, joint: 1}
  - {frame: "2", a: 0.5, alpha: 0, d: 0, joint: 99999999999999999999999}
joints:
  - {name: j1, position_min_deg: -90, position_max_deg: 90, velocity_max_deg_s: 30}
  - {name: j2, position_min_deg: -90, position_max_deg: 90, velocity_max_deg_s: 30}
initial_deg: [0, 0]
