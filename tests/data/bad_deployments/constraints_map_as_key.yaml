# expect: constraints_map_as_key.yaml:4:3: key 'joint_limit': has a key that is not a plain name
law: dls
joint_limit:
  {x: 1}: 2
