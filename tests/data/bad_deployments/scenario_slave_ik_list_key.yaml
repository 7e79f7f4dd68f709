# expect: key 'slave_ik': has a key that is not a plain name
name: s
trajectory:
  - {velocity_m_s: [0, 0, 0.01], duration_s: 1}
constraint: none
slave_ik: {damping: 0.1, ? [x] : 1}
