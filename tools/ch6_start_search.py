#!/usr/bin/python3
"""Start-pose search for a chapter 6 experiment (issue 25): runs the scenario's sim master without
DDS (teleop-master-offline, the stations' own MasterIk) from every start pose of a grid and ranks
them by criteria taken from the seed's text, so that a scenario's `master_initial_deg`
(an ASSUMPTION: the seed gives no start poses) is chosen by a reproducible search.

Criteria (what the seed's chapter 6 says of every experiment):
  - the constraint switches in mid-run, from outside its threshold (JLA, JVLC: "when the joint
    reaches the limit", "joint four reaches the sphere"): first active between 15 % and 85 % of
    the motion; the obstacle runs start inside the sphere, as the seed's do;
  - the start is not singular (task Jacobian's smallest singular value >= --min-start-sigma) and
    neither is the extended Jacobian while the constraint acts (>= --min-active-sigma);
  - the error's shape, per constraint (the seed's figures):
      jvlc         "an initial offset, then catches up" (+Z) / "increases, then constant" (+X):
                   shape = error at the end / error at activation (lower is better; <= 1 caught up)
      joint_limit  "tries to reach zero immediately" after the lock:
                   shape = error at the end / largest error before the lock
      obstacle     "no drastic change", the distance "slowly approaches" the threshold and is held:
                   shape = (largest error + |final distance - threshold|) / 10 mm
A start meeting every hard criterion is "feasible"; feasible starts are ranked by shape.

Usage: ch6_start_search.py --scenario config/scenarios/jvlc_plus_x.yaml
         [--grid "q3=-120:120:30" --grid "q4=30:150:30" ...] [--top 10] [--json OUT]
A joint without --grid keeps the scenario's start value. Prints the ranked table (markdown) and the
scenario's own start's line; exit 0, 1 when nothing is feasible, 2 on bad arguments.
"""
import argparse
import csv
import itertools
import json
import math
import os
import subprocess
import sys
import tempfile

import yaml

HERE = os.path.dirname(os.path.realpath(__file__))
ROOT = os.path.dirname(HERE)
QUANTITY = {"joint_volume": "joint_four_distance_m", "obstacle": "obstacle_distance_m",
            "joint_limit": "constrained_joint_rad"}


def parse_grid(text):
    """'q3=-120:120:30' -> (2, [-120, -90, ..., 120])."""
    try:
        name, spec = text.split("=")
        joint = int(name.strip().lstrip("q")) - 1
        lo, hi, step = (float(v) for v in spec.split(":"))
    except ValueError:
        raise argparse.ArgumentTypeError(f"'{text}': expected qN=FROM:TO:STEP (degrees)")
    if not 0 <= joint < 7 or step <= 0 or hi < lo:
        raise argparse.ArgumentTypeError(f"'{text}': joint 1..7, STEP > 0, TO >= FROM")
    values, v = [], lo
    while v <= hi + 1e-9:
        values.append(round(v, 6))
        v += step
    return joint, values


def run_offline(exe, scenario, start_deg, out):
    subprocess.run([exe, "--scenario", scenario, "--out", out, "--initial-deg", ",".join(f"{v:g}" for v in start_deg)],
                   check=True, capture_output=True, text=True)
    with open(out, newline="") as f:
        return list(csv.DictReader(f))


def judge(rows, constraint, threshold, hold_steps, motion_steps, args):
    """Metrics and feasibility of one run (rows of master_desired.csv)."""
    col = QUANTITY[constraint]
    value = [float(r[col]) for r in rows]
    error = [float(r["position_error_m"]) for r in rows]
    active = [r["active_constraint"] != "none" for r in rows]
    sigma = [float(r["min_singular_value"]) for r in rows]
    ext = [float(r["extended_min_singular_value"]) for r in rows]
    step = [float(r["ee_step_m"]) for r in rows]
    joint_step = [float(r["joint_step_max_rad"]) for r in rows]
    first = next((k for k, a in enumerate(active) if a), None)
    m = {"start_sigma": sigma[0], "first_active_s": None if first is None else (first - hold_steps) * 0.01,
         "max_error_mm": max(error) * 1e3, "end_error_mm": error[-1] * 1e3, "max_step_mm": max(step) * 1e3,
         "max_joint_step_deg": math.degrees(max(joint_step))}
    m["active_sigma"] = min((e for e, a in zip(ext, active) if a), default=None)
    problems = []
    if sigma[0] < args.min_start_sigma:
        problems.append("singular start")
    if first is None:
        problems.append("never active")
    elif m["active_sigma"] < args.min_active_sigma:
        problems.append("extended J singular")
    if constraint in ("joint_volume", "joint_limit") and first is not None:
        if not 0.15 * motion_steps <= first - hold_steps <= 0.85 * motion_steps:
            problems.append("not mid-run")
    if constraint == "obstacle" and value[0] >= threshold:
        problems.append("starts outside the sphere")
    if constraint == "jvlc" or constraint == "joint_volume":
        at = error[first] if first is not None else None
        m["shape"] = (error[-1] / at) if at else float("inf")
    elif constraint == "joint_limit":
        before = max(error[:first]) if first else 0.0
        m["shape"] = (error[-1] / before) if before else float("inf")
    else:
        m["final_distance_mm"] = value[-1] * 1e3
        m["shape"] = (max(error) + abs(value[-1] - threshold)) * 1e3 / 10.0
    m["problems"] = problems
    return m


def main(argv):
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--scenario", required=True)
    parser.add_argument("--grid", action="append", type=parse_grid, default=[],
                        help="qN=FROM:TO:STEP in degrees (repeatable); other joints keep the scenario's start")
    parser.add_argument("--top", type=int, default=10)
    parser.add_argument("--min-start-sigma", type=float, default=0.05)
    parser.add_argument("--min-active-sigma", type=float, default=0.05)
    parser.add_argument("--offline", default=os.path.join(ROOT, "build", "bin", "teleop-master-offline"))
    parser.add_argument("--constraints", default=os.path.join(ROOT, "config", "master", "wam_constraints.yaml"))
    parser.add_argument("--json", help="write every start's metrics here")
    args = parser.parse_args(argv)
    if not os.path.exists(args.offline):
        print(f"ch6_start_search: {args.offline} not built (deploy/build.sh)", file=sys.stderr)
        return 2
    with open(args.scenario) as f:
        scenario = yaml.safe_load(f)
    constraint = {"jvlc": "joint_volume", "jla": "joint_limit"}.get(scenario["constraint"], scenario["constraint"])
    if constraint not in QUANTITY:
        print(f"ch6_start_search: {args.scenario}: constraint {scenario['constraint']} has no search", file=sys.stderr)
        return 2
    with open(args.constraints) as f:
        params = yaml.safe_load(f)
    threshold = {"joint_volume": lambda p: p["joint_volume"]["radius"],
                 "obstacle": lambda p: p["obstacle"]["radius"],
                 "joint_limit": lambda p: math.radians(p["joint_limit"]["limit_deg"])}[constraint](params)
    base = scenario.get("master_initial_deg") or [0, 0, 0, 90, 0, 45, 0]
    hold_steps = int(round(float(scenario.get("start_delay_s", 0.5)) / scenario["time_step_s"]))
    motion_steps = int(round(sum(s["duration_s"] for s in scenario["trajectory"]) / scenario["time_step_s"]))
    axes = [[v] for v in base]
    for joint, values in args.grid:
        axes[joint] = values
    results = []
    with tempfile.TemporaryDirectory() as tmp:
        out = os.path.join(tmp, "run.csv")
        starts = list(itertools.product(*axes))
        if tuple(base) not in starts:
            starts.append(tuple(base))
        for n, start in enumerate(starts, 1):
            if n % 100 == 0:
                print(f"ch6_start_search: {n}/{len(starts)} starts", file=sys.stderr)
            try:
                rows = run_offline(args.offline, args.scenario, start, out)
            except subprocess.CalledProcessError as e:
                results.append({"start_deg": list(start), "problems": ["refused: " + e.stderr.strip()[:80]]})
                continue
            m = judge(rows, constraint, threshold, hold_steps, motion_steps, args)
            m["start_deg"] = list(start)
            results.append(m)
    feasible = sorted((r for r in results if not r["problems"]), key=lambda r: r["shape"])
    own = next(r for r in results if r["start_deg"] == list(base))

    def line(r):
        fa = "never" if r.get("first_active_s") is None else f"{r['first_active_s']:.2f}"
        sig = "n/a" if r.get("active_sigma") is None else f"{r['active_sigma']:.3f}"
        return (f"| {', '.join(f'{v:g}' for v in r['start_deg'])} | {r.get('start_sigma', 0):.3f} | {fa} | {sig} | "
                f"{r.get('max_error_mm', 0):.1f} | {r.get('end_error_mm', 0):.1f} | {r.get('max_joint_step_deg', 0):.2f} | "
                f"{r.get('shape', float('nan')):.2f} | "
                f"{'; '.join(r['problems']) or 'feasible'} |")
    print(f"{scenario['name']}: {len(results)} starts, {len(feasible)} feasible ({constraint}, threshold {threshold:g})")
    print("| start [deg] | start sigma | first active [s] | ext. sigma active | max err [mm] | end err [mm] | "
          "largest joint step [deg/cycle] | shape | verdict |")
    print("|---|---|---|---|---|---|---|---|---|")
    for r in feasible[:args.top]:
        print(line(r))
    print(line(own) + " (the scenario's start)")
    if args.json:
        with open(args.json, "w") as f:
            json.dump({"scenario": args.scenario, "constraint": constraint, "threshold": threshold,
                       "criteria": {"min_start_sigma": args.min_start_sigma, "min_active_sigma": args.min_active_sigma},
                       "results": results}, f, indent=1)
    return 0 if feasible else 1


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
