# Test deployment: local.yaml with a bad slave station value (rate_hz 0, below its minimum 1 Hz)
# (tests/integration, StartupFailure). Paths are relative to this file.
description: local.yaml with an invalid slave_station.rate_hz (integration test)

transport:
  domain_id: 42                      # ASSUMPTION: any id 0..232 not used by another deployment
  profiles_file: ../../../config/dds/profiles.xml
  participant_profile: teleop_participant
  topic_prefix: teleop
  # DDS Security (docs/security.md): authenticated discovery, per-topic permissions (deny by
  # default), streams encrypted. As local.yaml; the tests point
  # TELEOP_PKI_DIR at the build tree's development PKI.
  security:
    protection: encrypt              # encrypt | sign
    pki_dir: ../../../build/pki/local
    identity_ca: identity_ca.pem     # the rest relative to pki_dir; {name} = the station's --name
    permissions_ca: permissions_ca.pem
    governance: governance.p7s
    certificate: identities/{name}/cert.pem
    private_key: identities/{name}/key.pem
    permissions: identities/{name}/permissions.p7s
    domains: [0, 232]
    identities:                      # station name (--name): role; one certificate each
      master: master
      mapper: mapper
      slave: slave
      console: console               # teleopctl
      observer: observer             # recorder, report: reads everything, writes nothing

robots:
  master: ../../../config/robots/wam.yaml
  slave: ../../../config/robots/titan.yaml

master_station:
  rate_hz: 100                       # the seed's 10 ms time step
  driver: sim                        # sim: autonomous mode of chapter 6 | replay: a recorded CSV
  constraints: ../../../config/master/wam_constraints.yaml
  status_rate_hz: 10

mapper:
  scale_translation: 1.0             # C of eq 4.3 (the seed uses 1)
  scale_rotation: 1.0
  index_rpy_deg: [0, 0, 0]           # ASSUMPTION: master base axes aligned with the slave base axes
  master_timeout_s: 0.1
  status_rate_hz: 10

slave_station:
  rate_hz: 0                         # invalid on purpose: must be >= 1
  ik:
    method: dls                      # eq 4.11, iterated per cycle
    damping: 3.5                     # chapter 6.2
    max_iterations: 100
  command_timeout_s: 0.25            # ASSUMPTION: 25 missed master samples, then hold (0.1 s held spuriously under load on 2 cores)
  max_command_age_s: 0.25            # ASSUMPTION: older commands are stale
  max_resume_jump_m: 0.005           # ASSUMPTION: after a hold, refuse targets farther than 5 mm
  driver: sim
  time_constant_s: 0.03              # ASSUMPTION: hydraulic joint servo lag
  status_rate_hz: 10
