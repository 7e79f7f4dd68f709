# Network-namespace test bed (deploy/netns/run.sh): master host, slave host and console host as
# network namespaces of one machine, UDPv4 only, the mapper on the master host. The two-host
# deployment with the PKI in the build tree. run.sh writes per-run files built on this one
# (discovery profile, impairment) into its output folder. docs/deployment.md.
base: two_host_mapper_on_master.yaml
description: stations in separate network namespaces over UDPv4, mapper on the master host

transport:
  # deploy/netns/run.sh makes the PKI (make_pki.sh) into the build tree; TELEOP_PKI_DIR or
  # --pki-dir points elsewhere.
  security:
    pki_dir: ../../build/pki/netns
    # Test bed, not a production deployment: the netns tests move runs to private domains.
    purpose: development
    domains: [0, 232]
