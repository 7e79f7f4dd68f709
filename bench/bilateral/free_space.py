#!/usr/bin/python3
"""Free space with and without force feedback (docs/bilateral.md, "Free space"): each scenario
without contact runs through the three stations (teleop-launch) on config/deployments/local.yaml
(unilateral) and on config/deployments/local_force_feedback.yaml (the same with force feedback,
so the sim master is a device held by a modelled hand), and teleop-report's figures of merit are
compared: the master's tracking (the IK against what it was asked to follow: the scenario's path
without force feedback, the device with it), the slave's tracking (its EE against the command it
followed), and with force feedback the hand's lag (the scenario's path against the device).

  bench/bilateral/free_space.py --out DIR [--scenarios FILE ...] [--json FILE] [--markdown FILE]

Default scenarios: chapter 6's constraint runs (jla_*, obstacle_*, jvlc_*) and the demo.
Progress goes to stderr, one line per run.
"""
import argparse
import csv
import json
import os
import subprocess
import sys
import time

from bench_output import ROOT, add_run_arguments, write_results

SCENARIOS = ["demo", "jla_minus_x", "jla_plus_y", "obstacle_plus_y", "obstacle_plus_z", "jvlc_plus_x", "jvlc_plus_z"]
DEPLOYMENTS = {"off": "config/deployments/local.yaml", "on": "config/deployments/local_force_feedback.yaml"}


def tracking_cell(side, mode):
    """A side's tracking, max / RMS [mm], with force feedback off or on."""
    return lambda r: f"{r[f'{side}_max_mm_ff_{mode}']:.2f} / {r[f'{side}_rms_mm_ff_{mode}']:.2f}"


# The results table: each side's tracking off and on, then the hand's lag (on only).
COLUMNS = ([("scenario", "{scenario}")]
           + [(f"{side} tracking max / RMS [mm], off" if mode == "off" else "on", tracking_cell(side, mode))
              for side in ("master", "slave") for mode in ("off", "on")]
           + [("hand behind the path, max [mm] (on)", "{hand_lag_max_mm:.1f}")])


def hand_lag_mm(run_dir):
    """Largest distance between the scenario's path and the device (master_desired.csv) [mm]."""
    with open(os.path.join(run_dir, "master_desired.csv"), newline="") as f:
        rows = list(csv.DictReader(f))
    return max((sum((float(r[f"path_{a}"]) - float(r[f"desired_{a}"])) ** 2 for a in "xyz") ** 0.5
                for r in rows), default=float("nan")) * 1e3


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0],
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    add_run_arguments(parser)
    parser.add_argument("--scenarios", nargs="+", default=SCENARIOS,
                        help="scenario names in config/scenarios (default: the chapter 6 constraint runs and the demo)")
    args = parser.parse_args()
    launch, report = os.path.join(args.bin_dir, "teleop-launch"), os.path.join(args.bin_dir, "teleop-report")
    for tool in (launch, report):
        if not os.access(tool, os.X_OK):
            sys.exit(f"free_space: no {tool}: build first (deploy/build.sh)")
    os.makedirs(args.out, exist_ok=True)
    results = []
    for name in args.scenarios:
        scenario = os.path.join(ROOT, "config", "scenarios", name + ".yaml")
        if not os.path.exists(scenario):
            sys.exit(f"free_space: no scenario {scenario}")
        row = {"scenario": name}
        for mode, deployment in DEPLOYMENTS.items():
            run_dir = os.path.join(args.out, f"{name}_ff_{mode}")
            start = time.monotonic()
            for command in ([launch, "--scenario", scenario, "--config", os.path.join(ROOT, deployment), "--out",
                             run_dir, "--domain-id", str(args.domain_id)], [report, run_dir]):
                done = subprocess.run(command, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
                if done.returncode != 0:
                    sys.exit(f"free_space: {' '.join(command)} exited {done.returncode}:\n{done.stderr[-2000:]}")
            with open(os.path.join(run_dir, "report", "summary.json")) as f:
                summary = json.load(f)
            for side in ("master", "slave"):
                tracking = summary[f"{side}_tracking"]
                row[f"{side}_max_mm_ff_{mode}"] = 1e3 * tracking["max_m"]
                row[f"{side}_rms_mm_ff_{mode}"] = 1e3 * tracking["rms_m"]
            if mode == "on":
                row["hand_lag_max_mm"] = hand_lag_mm(run_dir)
            print(f"[{len(results) + 1}/{len(args.scenarios)}] {name}, force feedback {mode}: slave max "
                  f"{row[f'slave_max_mm_ff_{mode}']:.2f} mm ({time.monotonic() - start:.0f} s)", file=sys.stderr)
        results.append(row)
    write_results(results, COLUMNS, args.json, args.markdown)


if __name__ == "__main__":
    main()
