# Two machines on one LAN: the master host runs teleop-master, the slave host
# teleop-slave and teleop-mapper. UDPv4 only, multicast discovery. The same file goes on both hosts
# (docs/deployment.md); paths are relative to this file, so keep the config/ tree together.
description: two hosts over UDPv4 with multicast discovery, mapper on the slave host

transport:
  domain_id: 42                      # ASSUMPTION: any id 0..232 not used by another deployment on this network
  profiles_file: ../dds/udp_multicast.xml  # UDPv4 only, multicast discovery
  participant_profile: teleop_participant_udp
  topic_prefix: teleop
  # DDS Security (docs/security.md): authenticated discovery, per-topic permissions (deny by
  # default), streams encrypted. Make the PKI once (make_pki.sh
  # /etc/teleop/pki --deployment THIS_FILE) and copy to each host only its own identities' keys.
  security:
    protection: encrypt              # encrypt | sign
    pki_dir: /etc/teleop/pki
    identity_ca: identity_ca.pem     # the rest relative to pki_dir; {name} = the station's --name
    permissions_ca: permissions_ca.pem
    governance: governance.p7s
    certificate: identities/{name}/cert.pem
    private_key: identities/{name}/key.pem
    permissions: identities/{name}/permissions.p7s
    identities:                      # station name (--name): role; one certificate each
      master: master
      mapper: mapper
      slave: slave
      console: console               # teleopctl
      observer: observer             # recorder, report: reads everything, writes nothing

robots:
  master: ../robots/wam.yaml
  slave: ../robots/titan.yaml

master_station:
  rate_hz: 100                       # the seed's 10 ms time step
  driver: sim                        # sim: autonomous mode of chapter 6 | replay: a recorded CSV
  constraints: ../master/wam_constraints.yaml
  status_rate_hz: 10

mapper:
  scale_translation: 1.0             # C of eq 4.3 (the seed uses 1)
  scale_rotation: 1.0
  index_rpy_deg: [0, 0, 0]           # ASSUMPTION: master base axes aligned with the slave base axes
  master_timeout_s: 0.25             # ASSUMPTION: master stalls of >100 ms were seen under load
  max_sample_age_s: 0.25             # ASSUMPTION: master/slave samples older at arrival are stale (as the slave's max_command_age_s)
  status_rate_hz: 10

slave_station:
  rate_hz: 100
  ik:
    method: dls                      # eq 4.11, iterated per cycle
    # The seed's 3.5 (chapter 6.2, used by the titan_dls_* scenarios) damps every direction of
    # the Titan's Jacobian: ~93 iterations and 540 us per cycle, 28 % of cycles short of the
    # tolerance (docs/benchmarks.md). 0.05 m converges in one iteration (7 us) and still bounds
    # the step near singularities; ASSUMPTION chosen for the default deployment.
    damping: 0.05
    max_iterations: 100
  command_timeout_s: 0.25            # ASSUMPTION: 25 missed master samples, then hold (0.1 s held spuriously under load on 2 cores)
  max_command_age_s: 0.25            # ASSUMPTION: older commands are stale
  max_resume_jump_m: 0.005           # ASSUMPTION: after a hold, refuse targets farther than 5 mm
  driver: sim
  time_constant_s: 0.03              # ASSUMPTION: hydraulic joint servo lag
  status_rate_hz: 10
