#!/usr/bin/python3
"""Slave start-pose search for a chapter 6 Titan experiment (issue 25): runs the scenario's whole
chain without DDS (teleop-master-offline --slave-out: the sim master, the deployment's CSPM mapping
and the scenario's slave IK on a kinematic Titan, as the seed simulated it) from every Titan start
of a grid and ranks them, so that a scenario's `slave_start_deg` (an ASSUMPTION: the seed gives no
Titan start pose) is chosen by a reproducible search.

Criteria (the seed's 6.2: the Titan follows the master's path with a very small error, the
damped solve smooth; its start is "a working pose", section 6.2 gives none):
  - the Titan stays within reach and away from singularity along the whole path: the smallest
    singular value of its Jacobian >= --min-sigma, and no IK step ends at a joint limit;
  - ranked by the largest Titan EE error against its target at matched times (lower is better).
The offline chain has none of the slave station's safety rules (acceleration and travel bounds),
so the chosen start is checked by the scenario's own run (deploy/run_scenarios.sh).

Usage: ch6_slave_start_search.py --scenario config/scenarios/titan_kinematic_jvlc_plus_x.yaml
         [--grid "j2=15:75:15" --grid "j3=-120:-60:15" ...] [--top 10] [--json OUT]
A joint without --grid keeps the scenario's slave start (or the robot file's initial_deg).
Exit 0, 1 when no start is feasible, 2 on bad arguments.
"""
import argparse
import csv
import json
import os
import subprocess
import sys
import tempfile

import yaml

HERE = os.path.dirname(os.path.realpath(__file__))
ROOT = os.path.dirname(HERE)
sys.path.insert(0, HERE)
# The one grid syntax, run options and start grid of both searches.
from ch6_start_search import add_run_arguments, grid_starts, joint_grid, offline_missing  # noqa: E402
AT_JOINT_LIMIT = 3  # ik::SolveStatus::kAtJointLimit (common/ik/include/teleop/ik/solve_result.hpp)


def parse_grid(text):
    """A grid of the Titan's six joints: 'j3=-120:-60:15'."""
    return joint_grid(text, 6, "j")


def judge(rows, args):
    error = [float(r["position_error_m"]) for r in rows]
    sigma = [float(r["min_singular_value"]) for r in rows]
    m = {"max_error_mm": max(error) * 1e3, "rms_error_mm": (sum(e * e for e in error) / len(error)) ** 0.5 * 1e3,
         "end_error_mm": error[-1] * 1e3, "min_sigma": min(sigma)}
    problems = []
    if m["min_sigma"] < args.min_sigma:
        problems.append("near singular")
    if any(int(r["ik_status"]) == AT_JOINT_LIMIT for r in rows):
        problems.append("at a joint limit")
    m["problems"] = problems
    return m


def main(argv):
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--scenario", required=True)
    parser.add_argument("--grid", action="append", type=parse_grid, default=[],
                        help="jN=FROM:TO:STEP in degrees (repeatable); other joints keep the start")
    add_run_arguments(parser)
    parser.add_argument("--min-sigma", type=float, default=0.05, help="the Titan's smallest singular value, at least")
    parser.add_argument("--deployment", default=os.path.join(ROOT, "config", "deployments", "local.yaml"))
    args = parser.parse_args(argv)
    if offline_missing(args, "ch6_slave_start_search"):
        return 2
    with open(args.scenario) as f:
        scenario = yaml.safe_load(f)
    with open(os.path.join(ROOT, "config", "robots", "titan.yaml")) as f:
        robot_start = yaml.safe_load(f)["initial_deg"]
    base = scenario.get("slave_start_deg") or robot_start
    starts = grid_starts(base, args.grid, also=[robot_start])
    results = []
    with tempfile.TemporaryDirectory() as tmp:
        master_csv, slave_csv = os.path.join(tmp, "master.csv"), os.path.join(tmp, "slave.csv")
        for n, start in enumerate(starts, 1):
            if n % 50 == 0:
                print(f"ch6_slave_start_search: {n}/{len(starts)} starts", file=sys.stderr)
            done = subprocess.run([args.offline, "--scenario", args.scenario, "--out", master_csv, "--slave-out", slave_csv,
                                   "--deployment", args.deployment,
                                   "--slave-start-deg", ",".join(f"{v:g}" for v in start)],
                                  capture_output=True, text=True)
            if done.returncode != 0:
                results.append({"start_deg": list(start), "problems": ["refused: " + done.stderr.strip()[:80]]})
                continue
            with open(slave_csv, newline="") as f:
                m = judge(list(csv.DictReader(f)), args)
            m["start_deg"] = list(start)
            results.append(m)
    feasible = sorted((r for r in results if not r["problems"]), key=lambda r: r["max_error_mm"])

    def line(r, note=""):
        num = lambda key: "n/a" if key not in r else f"{r[key]:.2f}"
        return (f"| {', '.join(f'{v:g}' for v in r['start_deg'])} | {num('min_sigma')} | {num('max_error_mm')} | "
                f"{num('rms_error_mm')} | {num('end_error_mm')} | {'; '.join(r['problems']) or 'feasible'} |{note}")
    print(f"{scenario['name']}: {len(results)} Titan starts, {len(feasible)} feasible (smallest sigma >= {args.min_sigma})")
    print("| Titan start [deg] | smallest sigma | max err [mm] | RMS err [mm] | end err [mm] | verdict |")
    print("|---|---|---|---|---|---|")
    for r in feasible[:args.top]:
        print(line(r))
    by_start = {tuple(r["start_deg"]): r for r in results}
    print(line(by_start[tuple(base)], " (the scenario's start)"))
    if tuple(robot_start) != tuple(base):
        print(line(by_start[tuple(robot_start)], " (titan.yaml's initial_deg)"))
    if args.json:
        with open(args.json, "w") as f:
            json.dump({"scenario": args.scenario, "criteria": {"min_sigma": args.min_sigma}, "results": results}, f, indent=1)
    return 0 if feasible else 1


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
