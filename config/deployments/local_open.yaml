# OPEN deployment: local.yaml WITHOUT DDS Security. For trusted, isolated networks only
# (a developer's own machine): any process on the domain can command the arms and read their
# streams. Tools that hold no credentials use it; see docs/security.md.
base: local.yaml
description: master station, mapper and slave station on one host, without DDS Security (trusted networks only)

transport:
  security: open                     # no authentication, no access control, no encryption
