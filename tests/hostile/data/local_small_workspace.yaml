# Test deployment: local.yaml (secured) with a workspace box whose top is 0.23 m above the
# Titan's initial EE (z 0.37 m), so a slow drift reaches it within seconds
# (tests/hostile/test_credentialed.py, Drift). Paths are relative to this file.
base: ../../../config/deployments/local.yaml
description: local.yaml with a low workspace ceiling (hostile test)

slave_station:
  # ASSUMPTION (test use): a cell whose ceiling is 0.6 m above the slave base.
  workspace_max_m: [2.3, 1.6, 0.6]
