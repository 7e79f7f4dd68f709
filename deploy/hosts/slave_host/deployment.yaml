# Deployment file of the slave host (192.0.2.20), installed as /etc/teleop/deployment.yaml.
# Units on this host: teleop-slave@ (deploy/systemd). Mapper on the master host; to move it,
# enable teleop-mapper@ on the slave host instead (and not here). The repository's config/
# tree is installed as /opt/teleop/config (docs/deployment.md); this file changes only the
# discovery of two_host_mapper_on_master.yaml (unicast peers instead of multicast).
base: /opt/teleop/config/deployments/two_host_mapper_on_master.yaml
description: slave host of a two- or three-host deployment with unicast discovery

transport:
  profiles_file: /etc/teleop/unicast_peers.xml  # this host's copy of deploy/hosts/slave_host/unicast_peers.xml
  qos_file: /opt/teleop/config/dds/qos.xml     # the topics' QoS, the same on every host
  # DDS Security as in the base; the PKI is made once for all hosts (docs/security.md).
  # This host holds the CA certificates, the CRL, the governance and only the slave's key
  # (never the CA keys).
