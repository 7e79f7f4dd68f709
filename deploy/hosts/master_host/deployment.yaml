# Deployment file of the master host (192.0.2.10), installed as /etc/teleop/deployment.yaml.
# Units on this host: teleop-master@ and teleop-mapper@ (deploy/systemd). Mapper on the master host; to move it,
# enable teleop-mapper@ on the slave host instead (and not here). The repository's config/
# tree is installed as /opt/teleop/config (docs/deployment.md).
description: master host of a two- or three-host deployment with unicast discovery

transport:
  domain_id: 42                      # ASSUMPTION: any id 0..232 not used by another deployment on this network
  profiles_file: /etc/teleop/unicast_peers.xml  # this host's copy of deploy/hosts/master_host/unicast_peers.xml
  qos_file: /opt/teleop/config/dds/qos.xml     # the topics' QoS, the same on every host
  participant_profile: teleop_participant_udp
  topic_prefix: teleop
  # DDS Security (docs/security.md): authenticated discovery, per-topic permissions (deny by
  # default), streams encrypted. The PKI is made once for all hosts
  # (docs/security.md); this host holds the CA certificates, the governance and only the master's
  # and mapper's keys.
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
  master: /opt/teleop/config/robots/wam.yaml
  slave: /opt/teleop/config/robots/titan.yaml

master_station:
  rate_hz: 100                       # the seed's 10 ms time step
  driver: sim                        # sim: autonomous mode of chapter 6 | replay: a recorded CSV
  constraints: /opt/teleop/config/master/wam_constraints.yaml
  status_rate_hz: 10

mapper:
  scale_translation: 1.0             # C of eq 4.3 (the seed uses 1)
  scale_rotation: 1.0
  index_rpy_deg: [0, 0, 0]           # ASSUMPTION: master base axes aligned with the slave base axes
  master_timeout_s: 0.25             # ASSUMPTION: master stalls of >100 ms were seen under load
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
