#!/usr/bin/python3
"""Writes a per-run deployment file for deploy/netns/run.sh (deploy/netns/netns_run.py).

The file is built on a deployment file (config/deployments/netns_*.yaml, `base:` with its
absolute path, docs/parameters.md) and changes only the discovery profiles file and,
optionally, the security (open) and the transport.impairment section of one station's
participant.

    make_deployment.py BASE OUT [--profiles-file F] [--open]
                       [--delay-ms D --jitter-ms J --loss-pct P --seed S]

--open replaces the security section with 'open' (no DDS Security: for the discovery-server
runs, which Fast DDS 2.9 cannot secure).
"""
import argparse
import os
import sys

import yaml


def impairment_section(delay_ms, jitter_ms=0.0, loss_pct=0.0, seed=1):
    """transport.impairment with the keys of teleop::transport::ImpairmentParams (docs/impairment.md)."""
    return {"enabled": True, "delay_ms": float(delay_ms), "jitter_ms": float(jitter_ms),
            "loss_pct": float(loss_pct), "duplicate_pct": 0.0, "reorder_pct": 0.0, "seed": int(seed)}


def write_deployment(base, out, profiles_file=None, open_security=False, impairment=None):
    """Writes OUT: `base: BASE` and only the changes (profiles_file, security 'open' if asked, the
    impairment section of impairment_section() if given)."""
    transport = {}
    if open_security:
        transport["security"] = "open"
        transport["open_scope"] = "network"  # the namespaces stand in for separate hosts
    if profiles_file:
        transport["profiles_file"] = os.path.abspath(profiles_file)
    if impairment is not None:
        transport["impairment"] = impairment
    doc = {"base": os.path.abspath(base), "description": "per-run file of deploy/netns/run.sh"}
    if transport:
        doc["transport"] = transport
    with open(out, "w", encoding="utf-8") as f:
        f.write("# Written by deploy/netns/make_deployment.py: %s with these changes\n" % os.path.abspath(base))
        yaml.safe_dump(doc, f, sort_keys=False, default_flow_style=None)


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
    impairment = (None if args.delay_ms is None
                  else impairment_section(args.delay_ms, args.jitter_ms, args.loss_pct, args.seed))
    write_deployment(args.base, args.out, args.profiles_file, args.open, impairment)
    return 0


if __name__ == "__main__":
    sys.exit(main())
