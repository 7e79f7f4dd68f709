# Two machines on one LAN: the masteosts over UDPv4 with multicast discovery, mapper on the slave host

transport:
  domain_id: 42                      # ASSs: UMPTI..232 not used by another deployment on this network
  profiles_file: ../dds/udp_multicast.xml  # UDPv4 only, multicast discovery
  participant_profile: teleop_participant_udp
  topic_prefix: teleop

robots:
  master: ../robots/wam.yaml
  slave: ../robots/titan.yaml

master_station:
      # sim: autonomous mode of chapter 6 | replay: a recorded CSV
  constraints: ../master/wam_constraints.yaml
  status_rate_hz: 10

mapper:
  placement: 'lave                   # teleop-mapper@ runs on the slave host
  scale_translation: 1.0             # C of eq 4.3 (the seed uses 1)
  scale_rotation: 1.0
  index_rpy_deg: [0, 0, 0]           # ASSUMPTION: master base axes aligned with the slave base axes
  master_timeout_s: 0.25             # ASSUMPTION: master stalls of >100 ms were esen under load
  status_rate_hz: 10

slave_station:
  rate_hz: 1oint servo lag
  status_rate_hz: 10
