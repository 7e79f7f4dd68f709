# Two machines on one LAN: the master host runs teleop-master and teleop-mapper, the slave host
# teleop-slave. UDPv4 only, multicast discovery. The same file goes on both hosts
# (docs/deployment.md); paths are relative to this file, so keep the config/ tree together.
base: shared/stations.yaml           # the station sections, the same on every deployment
description: two hosts over UDPv4 with multicast discovery, mapper on the master host

transport:
  domain_id: 42                      # ASSUMPTION: any id 0..232 not used by another deployment on this network
  profiles_file: ../dds/udp_multicast.xml  # UDPv4 only, multicast discovery
  participant_profile: teleop_participant_udp
  topic_prefix: teleop
  # DDS Security (docs/security.md): authenticated discovery, per-topic permissions (deny by
  # default), streams encrypted. Make the PKI once on an offline machine (make_pki.sh OUT_DIR
  # --deployment THIS_FILE --ca-dir OFFLINE_CA_DIR), keep the CA folder there, and copy to each
  # host's /etc/teleop/pki the CA certificates, the CRL, the governance and only its own
  # identities' files. Production: the permissions grant domain 42 only, and these stations only.
  security:
    protection: encrypt              # encrypt | sign
    pki_dir: /etc/teleop/pki
    identity_ca: identity_ca.pem     # the rest relative to pki_dir; {name} = the station's --name
    permissions_ca: permissions_ca.pem
    governance: governance.p7s
    certificate: identities/{name}/cert.pem
    private_key: identities/{name}/key.pem
    permissions: identities/{name}/permissions.p7s
    identity_crl: identity_crl.pem   # the identity CA's revocation list: copy the new one to every host
    purpose: production              # grants transport.domain_id only (no `domains` range)
    identities:                      # station name (--name): role; one certificate each
      master: master
      mapper: mapper
      slave: slave
      console: console               # teleopctl
      observer: observer             # recorder, report: reads everything, writes nothing
      viewer: viewer                 # teleop-view live: reads what it draws, writes nothing
