# Test deployment: local_force_feedback.yaml with the passivity controllers off (observers only)
# (tests/integration/test_force_feedback.py, ContactWithoutPassivity).
base: ../../../config/deployments/local_force_feedback.yaml
description: local_force_feedback.yaml without passivity control (integration test)

force_feedback:
  passivity: false
  # A rate bound that bites at the master's 100 Hz (3000 N/s allows 30 N a cycle, more than the
  # whole 15 N range): 2 N a cycle, so the test sees the bound at work.
  max_force_rate_n_s: 200
