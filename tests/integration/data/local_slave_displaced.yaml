# Test deployment: local.yaml with the simulated Titan started away from the robot file's
# initial_deg (tests/integration/test_slave_safety.py, DisplacedStart). Paths are relative to this file.
base: ../../../config/deployments/local.yaml
description: local.yaml with the sim arm starting displaced (integration test)

slave_station:
  # ASSUMPTION (test use): a few degrees away from titan.yaml's initial_deg [0, 45, -90, 45, 0, 0]
  # on every joint, as an arm left elsewhere by a previous session or sagged under its load.
  sim_start_deg: [6, 41, -86, 49, 4, -5]
