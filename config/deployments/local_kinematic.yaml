# local.yaml with the kinematic slave driver (no servo lag), as the seed simulated the Titan:
# the chapter-6 reproduction runs (deploy/run_scenarios.sh) use it.
base: local.yaml
description: as local.yaml, with the kinematic slave driver (no servo lag), as the seed simulated the Titan

slave_station:
  driver: kinematic                  # no servo lag: the seed's kinematic (RoboWorks) simulation, for like-for-like Titan errors
