# The default deployment (local.yaml, DDS Security on) with the Titan behind a wire: the slave
# station drives it through the UDP driver plugin (teleop_slave_udp) and a robot-side process
# owns the arm (docs/drivers.md "The wire"). Start the robot process first:
#   build/bin/teleop-robot-sim --robot config/robots/titan.yaml --port 47100
# then the stations (teleop-launch --config config/deployments/local_titan_wire.yaml ...).
base: local.yaml
description: master station, mapper and slave station on one host; the Titan behind UDP (teleop-robot-sim)

slave_station:
  driver: plugin
  driver_plugin: teleop_slave_udp
  driver_params:
    robot: 127.0.0.1:47100      # assumption: the robot process's address (teleop-robot-sim --port)
    connect_timeout_s: 2.0
  # The wire's exchange at the robot's 1 kHz on the driver's own thread, decoupled from the
  # station's loop and DDS (docs/drivers.md "The driver's own thread"). Assumption: no
  # real-time priority by default (it needs CAP_SYS_NICE); a lab sets priority and cpus.
  driver_thread:
    rate_hz: 1000
