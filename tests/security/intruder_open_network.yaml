# The uncredentialed intruder of the security tests: the open deployment, widened to every
# interface (an attacker is not bound by the project's confinement of open deployments to
# loopback, docs/security.md "Open deployments"), so that it reaches the secured stations
# however they bind.
base: ../../config/deployments/local_open.yaml
transport:
  open_scope: network
