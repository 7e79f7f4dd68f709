# Test deployment: local.yaml with the simulated Titan started away from the robot file's
# initial_deg (tests/integration/test_slave_safety.py, DisplacedStart). Paths are relative to this file.
base: ../../../config/deployments/local.yaml
description: local.yaml with the sim arm starting displaced (integration test)

slave_station:
  # ASSUMPTION (test use): a few degrees away from titan.yaml's initial_deg [0, 45, -90, 45, 0, 0]
  # on every joint, as an arm left elsewhere by a previous session or sagged under its load.
  sim_start_deg: [6, 41, -86, 49, 4, -5]
  # Looser than its default (0.05 m) by more than twice, on purpose: the slave must say so at
  # start-up (test_warns_of_a_loose_bound). The demo's tracking stays far below either value.
  max_tracking_error_m: 0.11
