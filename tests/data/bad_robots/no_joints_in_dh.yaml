# expect: key 'dh': has no joint rows
name: planar
dh:
  - {frame: "1", a: 0.5, alpha: 0, d: 0}
joints: []
initial_deg: []
