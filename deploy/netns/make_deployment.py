#!/usr/bin/python3
"""Writes a per-run deployment file for deploy/netns/run.sh.

The file is built on a deployment file (config/deployments/netns_*.yaml, `base:` with its
absolute path, docs/parameters.md) and changes only the discovery profiles file and,
optionally, the transport.impairment section of one station's participant.

    make_deployment.py BASE OUT [--profiles-file F] [--open]
                       [--delay-ms D --jitter-ms J --loss-pct P --seed S]

--open replaces the security section with 'open' (no DDS Security: for the discovery-server
runs, which Fast DDS 2.9 cannot secure).
"""
import argparse
import os
import sys

import yaml


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("base")
    parser.add_argument("out")
    parser.add_argument("--profiles-file")
    parser.add_argument("--open", action="store_true", help="transport.security: open")
    parser.add_argument("--delay-ms", type=float)
    parser.add_argument("--jitter-ms", type=float, default=0.0)
    parser.add_argument("--loss-pct", type=float, default=0.0)
    parser.add_argument("--seed", type=int, default=1)
    args = parser.parse_args()

    transport = {}
    if args.open:
        transport["security"] = "open"
    if args.profiles_file:
        transport["profiles_file"] = os.path.abspath(args.profiles_file)
    if args.delay_ms is not None:
        # Keys of teleop::transport::ImpairmentParams (docs/impairment.md).
        transport["impairment"] = {
            "enabled": True,
            "delay_ms": args.delay_ms,
            "jitter_ms": args.jitter_ms,
            "loss_pct": args.loss_pct,
            "duplicate_pct": 0.0,
            "reorder_pct": 0.0,
            "seed": args.seed,
        }
    doc = {"base": os.path.abspath(args.base), "description": "per-run file of deploy/netns/run.sh"}
    if transport:
        doc["transport"] = transport
    with open(args.out, "w", encoding="utf-8") as f:
        f.write("# Written by deploy/netns/make_deployment.py: %s with these changes\n" % os.path.abspath(args.base))
        yaml.safe_dump(doc, f, sort_keys=False, default_flow_style=None)
    return 0


if __name__ == "__main__":
    sys.exit(main())
