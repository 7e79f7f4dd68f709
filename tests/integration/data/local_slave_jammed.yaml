# Test deployment: the displaced start of local_slave_displaced.yaml, and the elbow pitch (q3)
# stuck (a jammed hydraulic valve) 1 s after the arm first moves
# (tests/integration/test_slave_safety.py, JammedJoint). Paths are relative to this file.
base: local_slave_displaced.yaml
description: local.yaml with the sim arm starting displaced and its elbow jamming (integration test)

slave_station:
  sim_jam_joint: 3                   # ASSUMPTION (test use): q3, elbow pitch, moves on the demo's box
  sim_jam_after_s: 1.0               # ASSUMPTION (test use): mid-way along the box's first side
