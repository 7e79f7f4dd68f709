#!/usr/bin/python3
"""Writes a per-run deployment file for deploy/netns/run.sh (deploy/netns/netns_run.py).

Reads a deployment file (config/deployments/netns_*.yaml), makes every path in it absolute (the
copy lives in the run folder, far from the files it names), and sets the discovery profiles file
and, optionally, the transport.impairment section of one station's participant. The result is
plain YAML (comments are not kept).

    make_deployment.py BASE OUT [--profiles-file F] [--open]
                       [--delay-ms D --jitter-ms J --loss-pct P --seed S]

transport.security.pki_dir is made absolute too; --open replaces the security section with
'open' (no DDS Security: for the discovery-server runs, which Fast DDS 2.9 cannot secure).
"""
import argparse
import os
import sys

import yaml

# Keys whose values are paths relative to the deployment file (docs of each section).
PATH_KEYS = [
    ("transport", "profiles_file"),
    ("transport", "qos_file"),
    ("robots", "master"),
    ("robots", "slave"),
    ("master_station", "constraints"),
    ("master_station", "replay_file"),
]


def impairment_section(delay_ms, jitter_ms=0.0, loss_pct=0.0, seed=1):
    """transport.impairment with the keys of teleop::transport::ImpairmentParams (docs/impairment.md)."""
    return {"enabled": True, "delay_ms": float(delay_ms), "jitter_ms": float(jitter_ms),
            "loss_pct": float(loss_pct), "duplicate_pct": 0.0, "reorder_pct": 0.0, "seed": int(seed)}


def write_deployment(base, out, profiles_file=None, open_security=False, impairment=None):
    """Writes OUT from BASE: paths absolute, profiles_file, security 'open' if asked, and the
    impairment section (impairment_section()) if given."""
    with open(base, encoding="utf-8") as f:
        doc = yaml.safe_load(f)
    base_dir = os.path.dirname(os.path.abspath(base))
    for section, key in PATH_KEYS:
        value = (doc.get(section) or {}).get(key)
        if isinstance(value, str) and value and not os.path.isabs(value):
            doc[section][key] = os.path.normpath(os.path.join(base_dir, value))
    security = doc.get("transport", {}).get("security")
    if isinstance(security, dict) and isinstance(security.get("pki_dir"), str) \
            and not os.path.isabs(security["pki_dir"]):
        security["pki_dir"] = os.path.normpath(os.path.join(base_dir, security["pki_dir"]))
    if open_security:
        doc["transport"]["security"] = "open"
    if profiles_file:
        doc["transport"]["profiles_file"] = os.path.abspath(profiles_file)
    if impairment is not None:
        doc["transport"]["impairment"] = impairment
    with open(out, "w", encoding="utf-8") as f:
        f.write("# Written by deploy/netns/make_deployment.py from %s\n" % os.path.abspath(base))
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
