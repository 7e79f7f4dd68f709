# expect: scenario_list_as_key.yaml:4:49: key 'trajectory[0]': has a key that is not a plain name
name: s
trajectory:
  - {velocity_m_s: [0, 0, 0.01], duration_s: 1, [a, b]: 1}
constraint: none
