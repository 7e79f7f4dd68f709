#!/usr/bin/python3
"""Collects the summary.json of several runs (teleop-report) into one markdown table of the
chapter 6 results, next to what the seed reports. Usage: scenario_results.py RUN_DIR... > table.md
"""
import argparse
import json
import os
import sys

# What the seed says of each experiment (chapter 6), for the side-by-side column.
SEED = {
    "jla_plus_y": "WAM: large error at the start, sudden change when the -30 deg lock takes over (Fig 6.2-6.4)",
    "jla_minus_x": "WAM: as above for -X (Fig 6.5-6.6); JLA rejected for its abrupt error",
    "obstacle_plus_z": "WAM: tracks with minimum error, error decays asymptotically (Fig 6.8-6.10)",
    "obstacle_plus_y": "WAM: smooth error over time (Fig 6.11-6.13)",
    "jvlc_plus_z": "WAM: initial offset, catches up; Titan max error 0.5 mm (Fig 6.15-6.19)",
    "jvlc_plus_x": "WAM: error rises then constant; Titan error very small (Fig 6.20-6.23)",
    "titan_dls_plus_z": "Titan DLS 3.5: error peaks early, then decreases slowly (Fig 6.24)",
    "titan_dls_xz": "Titan DLS 3.5: as above in the X-Z plane (Fig 6.25)",
    "demo": "(not in the seed)",
}


def mm(value):
    return "n/a" if value is None else f"{value * 1e3:.2f}"


def row(summary):
    name = summary["scenario"]["name"]
    master = summary.get("master_tracking", {})
    slave = summary.get("slave_tracking", {})
    path = summary.get("mapping_path", {})
    constraints = summary.get("constraints", {})
    active = constraints.get("active", "none")
    c = constraints.get(active, {}) if active and active != "none" else {}
    if c.get("available"):
        unit = c.get("unit", "")
        scale, shown = (180.0 / 3.141592653589793, "deg") if unit == "rad" else (1e3, "mm")
        constraint = (f"{active}: {c['min_value'] * scale:.1f}..{c['max_value'] * scale:.1f} {shown} "
                      f"(threshold {c['threshold'] * scale:.1f}), exceeded by "
                      f"{(c.get('exceeded_after_feasible_by') or c.get('exceeded_by') or 0.0) * scale:.1f}")
    else:
        constraint = active or "none"
    latency = summary.get("latency", {})
    p50 = latency.get("p50_ms")
    return (f"| {name} | {mm(master.get('max_m'))} / {mm(master.get('rms_m'))} | "
            f"{mm(slave.get('max_m'))} / {mm(slave.get('rms_m'))} | {mm(path.get('lag_free_max_m'))} | "
            f"{constraint} | {'n/a' if p50 is None else f'{p50:.2f}'} | {SEED.get(name, '')} |")


def main(argv):
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("runs", nargs="+", help="run folders with report/summary.json")
    args = parser.parse_args(argv)
    print("| scenario | master max / RMS [mm] | slave max / RMS [mm] | slave path, lag-free max [mm] | "
          "constraint (min..max, threshold) | e2e p50 [ms] | seed |")
    print("|---|---|---|---|---|---|---|")
    for run in args.runs:
        path = os.path.join(run, "report", "summary.json")
        try:
            with open(path) as f:
                print(row(json.load(f)))
        except (OSError, ValueError, KeyError) as e:
            print(f"scenario_results: {path}: {e}", file=sys.stderr)
            return 1
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
