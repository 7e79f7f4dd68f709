# The force feedback deployment without DDS Security (hostile tests: teleop-hostile holds no
# credentials, the stations' own checks are under test).
base: ../../../config/deployments/local_force_feedback.yaml
description: local_force_feedback.yaml without DDS Security (hostile tests; trusted networks only)

transport:
  security: open
