# The latency benchmark's growth runs on a secured deployment (bench/latency/run_latency.sh with
# GROWTH_DEPLOYMENT=config/deployments/bench_growth.yaml): local.yaml with seven more slave-role
# identities, slave2..slave8 (several slaves following one master), in a PKI of its own, so that
# the development PKI of local.yaml holds only the stations, the console, the observer and the viewer.
# run_latency.sh makes this PKI (deploy/security/make_pki.sh BUILD_DIR/pki/bench_growth
# --deployment THIS_FILE) and points the growth runs at it. Benchmarks only.
base: local.yaml
description: local.yaml with the latency benchmark's extra slaves slave2..slave8 and their own PKI (benchmarks only)

transport:
  security:
    pki_dir: ../../build/pki/bench_growth   # relative to this file; the build tree, not committed
    identities:                            # added to local.yaml's master, mapper, slave, console, observer, viewer
      slave2: slave
      slave3: slave
      slave4: slave
      slave5: slave
      slave6: slave
      slave7: slave
      slave8: slave
