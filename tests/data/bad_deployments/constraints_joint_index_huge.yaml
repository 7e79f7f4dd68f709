# expect: key 'joint_limit.joint_index': value 4294967296 is out of range (expected an integer in [0, 11])
law: dls
joint_limit: {joint_index: 4294967296}
