# All three stations on this machine (multi-process loopback). Paths are relative to this file.
# The station sections (robots, rates, mapping, limits, drivers) are those of shared/stations.yaml.
base: shared/stations.yaml
description: master station, mapper and slave station as separate processes on one host

transport:
  domain_id: 42                      # ASSUMPTION: any id 0..232 not used by another deployment
  profiles_file: ../dds/profiles.xml
  participant_profile: teleop_participant
  topic_prefix: teleop
  # DDS Security (docs/security.md): authenticated discovery, per-topic permissions (deny by
  # default), streams encrypted. The development PKI is made on first use by deploy/demo.sh and
  # the test set-up (deploy/security/make_pki.sh BUILD/pki/local --deployment THIS_FILE); it is
  # never committed. TELEOP_PKI_DIR or --pki-dir points a run at another PKI.
  security:
    protection: encrypt              # encrypt | sign: what AES-GCM-GMAC does to data and discovery
    pki_dir: ../../build/pki/local   # relative to this file; the build tree, not committed
    identity_ca: identity_ca.pem     # the rest relative to pki_dir; {name} = the station's --name
    permissions_ca: permissions_ca.pem
    governance: governance.p7s
    certificate: identities/{name}/cert.pem
    private_key: identities/{name}/key.pem
    permissions: identities/{name}/permissions.p7s
    # ASSUMPTION: the development PKI grants every domain, so tests and benchmarks can move a run
    # to a private domain with --domain-id; a production deployment grants only its own.
    domains: [0, 232]
    identities:                      # station name (--name): role; one certificate each
      master: master
      mapper: mapper
      slave: slave
      console: console               # teleopctl, and teleop-launch's operator commands
      observer: observer             # teleop-launch's recorder: reads everything, writes nothing
      slave2: slave                  # bench/latency growth runs: several slaves on one master
      slave3: slave
      slave4: slave
      slave5: slave
      slave6: slave
      slave7: slave
      slave8: slave
