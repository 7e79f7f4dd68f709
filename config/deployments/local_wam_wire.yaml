# The default deployment (local.yaml, DDS Security on) with the master device behind a wire: the
# master station reads the WAM through the UDP driver plugin (teleop_master_udp) from a robot-side
# process that owns the device (docs/drivers.md "The wire"). Start the device process first, e.g.
# one replaying a recorded trajectory as an operator's hand would move the WAM:
#   build/bin/teleop-robot-sim --robot config/robots/wam.yaml --port 47101 --replay master_joint_state.csv
# (a run's recording, or any CSV with columns t_ns,seq,q1..q7: the replay driver's file)
# then the stations (teleop-launch --config config/deployments/local_wam_wire.yaml ...).
base: local.yaml
description: master station, mapper and slave station on one host; the WAM behind UDP (teleop-robot-sim --replay)

master_station:
  driver: plugin
  driver_plugin: teleop_master_udp
  driver_params:
    robot: 127.0.0.1:47101      # assumption: the device process's address (teleop-robot-sim --port)
    connect_timeout_s: 2.0
