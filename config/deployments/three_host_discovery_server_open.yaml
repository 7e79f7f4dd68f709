# Three machines: master host (teleop-master, teleop-mapper), slave host (teleop-slave) and a
# console host that runs the Fast DDS Discovery Server (`fastdds discovery -i 0 -l IP -p 11811`)
# and teleopctl / teleop-launch's recorder. UDPv4 only; no multicast needed. Set the server's
# address in ../dds/discovery_server_client.xml. The same file goes on every host.
base: shared/stations.yaml           # the station sections, the same on every deployment
description: three hosts over UDPv4 with a Discovery Server on the console host, mapper on the master host

transport:
  domain_id: 42                      # ASSUMPTION: any id 0..232 not used by another deployment on this network
  profiles_file: ../dds/discovery_server_client.xml  # UDPv4 only, Discovery Server client
  participant_profile: teleop_participant_udp
  topic_prefix: teleop
  # OPEN: Fast DDS 2.9 does not combine a discovery server with DDS Security, so this deployment
  # runs without authentication or encryption: trusted, isolated networks only (docs/security.md).
  # Use two_host_*.yaml or deploy/hosts/ (unicast peers, secured) anywhere else.
  security: open
  open_scope: network               # open AND reachable from the other hosts: said explicitly
