# Two machines on one LAN: the master host runs teleop-master, the slave host teleop-slave and
# teleop-mapper. The same settings as two_host_mapper_on_master.yaml (where the mapper runs is
# which host starts it, docs/deployment.md); the same file goes on both hosts.
base: two_host_mapper_on_master.yaml
description: two hosts over UDPv4 with multicast discovery, mapper on the slave host
