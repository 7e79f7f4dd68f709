# All three stations on this machine (multi-process loopback). Paths are relative to this file.
# The station sections (robots, rates, mapping, limits, drivers) are those of shared/stations.yaml.
base: shared/stations.yaml
description: master station, mapper and slave station as separate processes on one host

transport:
  domain_id: 42                      # ASSUMPTION: any id 0..232 not used by another deployment
  profiles_file: ../dds/profiles.xml
  # UDPv4 only, no shared memory and no data-sharing: a station restarted after a crash is heard
  # again, and hears again, within 2 s; Fast DDS 2.9's shared memory took 2-4 s and sometimes never
  # (docs/restart_recovery.md, bench/restart). The e2e latency cost on one host is within the
  # run-to-run noise (bench/results/restart.md).
  participant_profile: teleop_participant_udp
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
    identity_crl: identity_crl.pem   # the identity CA's revocation list (make_pki.sh --revoke NAME)
    # DEVELOPMENT PKI: it grants every domain 0..232, so tests and benchmarks can move a run to a
    # private domain with --domain-id. A production deployment (two_host_*.yaml, deploy/hosts)
    # grants only its own domain: make_pki.sh refuses a wider grant without this purpose.
    purpose: development
    domains: [0, 232]
    identities:                      # station name (--name): role; one certificate each
      master: master
      mapper: mapper
      slave: slave
      console: console               # teleopctl, and teleop-launch's operator commands
      observer: observer             # teleop-launch's recorder: reads everything, writes nothing
      viewer: viewer                 # teleop-view live: reads what it draws, writes nothing
      ros2_mirror: observer          # teleop-ros2-mirror: reads everything, writes nothing here
    # The latency benchmark's extra slaves (slave2..slave8) are not here: they are identities of the
    # benchmark's own deployment and PKI (bench_growth.yaml).

# The ROS 2 mirror (docs/ros2.md): teleop-ros2-mirror republishes the system for rviz2, ros2 topic
# echo, rosbag2 and Foxglove on its own open domain (UDP only). This development deployment allows it.
ros2_mirror:
  enabled: true
  domain_id: 0                       # ASSUMPTION: ROS 2's default ROS_DOMAIN_ID
  rate_hz: 30
  namespace: teleop
