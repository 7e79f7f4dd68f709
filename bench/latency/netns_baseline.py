#!/usr/bin/python3
"""The raw Fast DDS chain of the latency benchmark across the netns test bed's hosts.

Builds the same network namespaces as deploy/netns/run.sh (master host, slave host, console host
on a bridge, UDPv4 only) and runs teleop_dds_pingpong's 2-hop chain with each process on the host
of the station whose place it takes: source = master station (master host), relay = mapper (the
--placement host), sink = slave station (slave host). The stations' run in the same namespaces
(deploy/netns/run.sh with the same --placement and discovery profile) is the system side of the
comparison. Always removes the namespaces and the processes left in them.

Exit codes: 0 ok; 1 the chain failed; 2 bad arguments; 77 not root or no network namespaces.
"""
import argparse
import os
import subprocess
import sys

HERE = os.path.dirname(os.path.realpath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))
sys.path.insert(0, os.path.join(ROOT, "deploy", "netns"))

import netns_run  # noqa: E402  (the test bed: namespaces, veths, teardown)


def main(argv):
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--pingpong", required=True, metavar="EXE", help="teleop_dds_pingpong")
    parser.add_argument("--rate-hz", type=float, required=True)
    parser.add_argument("--duration-s", type=float, required=True)
    parser.add_argument("--placement", choices=("master", "slave"), default="master",
                        help="host of the relay (the mapper's host; default: master)")
    parser.add_argument("--domain-id", type=int, default=0, help="DDS domain (each run has its own network)")
    parser.add_argument("--out", required=True, metavar="FILE", help="the pingpong's JSON result")
    args = parser.parse_args(argv)
    if not os.access(args.pingpong, os.X_OK):
        parser.error(f"--pingpong '{args.pingpong}' is not an executable")
    bed = netns_run.Testbed()
    try:
        if os.geteuid() != 0:
            raise netns_run.Skip("network namespaces need root")
        netns_run.remove_stale_namespaces()
        bed.build_network()
        command = ["ip", "netns", "exec", bed.ns["console"], os.path.realpath(args.pingpong), "--hops", "2",
                   "--mode", "raw", "--rate-hz", str(args.rate_hz), "--duration-s", str(args.duration_s),
                   "--domain-id", str(args.domain_id),
                   "--profiles", os.path.join(ROOT, "config", "dds", netns_run.PROFILES["multicast"]),
                   "--participant-profile", "teleop_participant_udp", "--out", os.path.realpath(args.out),
                   "--netns", f"source={bed.ns['master']}", "--netns", f"relay={bed.ns[args.placement]}",
                   "--netns", f"sink={bed.ns['slave']}"]
        return 0 if subprocess.run(command).returncode == 0 else 1
    except netns_run.Skip as e:
        print(f"netns_baseline: SKIP: {e}", file=sys.stderr)
        return netns_run.SKIP
    finally:
        bed.teardown()


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
