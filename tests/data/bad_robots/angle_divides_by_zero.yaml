# expect: angle_divides_by_zero.yaml:5:33: key 'dh[1].alpha': value 'pi / 0' divides by zero (expected an angle such as pi/2)
name: planar
dh:
  - {frame: "1", a: 0.5, alpha: 0, d: 0, joint: 1}
  - {frame: "2", a: 0.5, alpha: pi / 0, d: 0, joint: 2}
joints:
  - {name: j1, position_min_deg: -90, position_max_deg: 90, velocity_max_deg_s: 30}
  - {name: j2, position_min_deg: -90, position_max_deg: 90, velocity_max_deg_s: 30}
initial_deg: [0, 0]
