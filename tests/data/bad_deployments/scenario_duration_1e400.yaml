# expect: key 'trajectory[0].duration_s': value '1e400' is out of range
name: s
trajectory:
  - {velocity_m_s: [0, 0, 0.01], duration_s: 1e400}
constraint: none
