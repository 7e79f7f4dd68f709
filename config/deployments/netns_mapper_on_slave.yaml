# Network-namespace test bed (deploy/netns/run.sh), the mapper on the slave host: the settings of
# netns_mapper_on_master.yaml; run.sh starts the mapper in the slave host's namespace.
base: netns_mapper_on_master.yaml
description: stations in separate network namespaces over UDPv4, mapper on the slave host
