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
  for the obstacle also (6.1.2, Fig 6.10: "increasing the distance to the threshold. Once it has
  reached the threshold ... maintaining the distance at the threshold"; the shoulder pitch "does
  not exceed 15 deg"): the distance comes within 2 mm of the threshold, does not go back in by more
  than 2 mm, ends within --held-mm of it, and the shoulder pitch stays at most --max-pitch-deg
  once the point is out.
A start meeting every hard criterion is "feasible"; feasible starts are ranked by shape.

The obstacle's centre is the other value the seed leaves open ("at the armrest"). With
--centre-depth the search also places it: for each start, the centre is put at the avoiding
point's start position plus (radius - depth) n, so that the point starts `depth` inside the sphere,
for every depth of the range and every direction n of --centre-directions (evenly spread on the
unit sphere, only those with n_x > 0: the sphere on the operator's side of the upper arm, where the
seed's arm falls). The chosen centre is printed with each line; put it in
config/master/wam_constraints.yaml (obstacle.centre_base) and the start in the scenario files.

The gains, the hold and the EE speed cap are values the seed leaves open too: --set KEY=V1,V2,...
(repeatable) tries every combination of them, KEY a key of the constraints file (dotted for a
section: position_gain, max_ee_speed, joint_volume.gain) or of the scenario (scenario.start_delay_s);
each candidate is then a start with one combination (the files' own values are always tried).

Several --scenario files are judged together (one arm at one armrest: the same start and centre
for the obstacle's +Z and +Y runs): a candidate is feasible when it is feasible in every one, and
its shape is the worst of them. The grid is built on the first file's start.

Usage: ch6_start_search.py --scenario config/scenarios/jvlc_plus_x.yaml
         [--grid "q3=-120:120:30" --grid "q4=30:150:30" ...] [--top 10] [--json OUT]
       ch6_start_search.py --scenario config/scenarios/obstacle_plus_z.yaml
         --scenario config/scenarios/obstacle_plus_y.yaml --centre-depth 2:20:6 --centre-directions 60
A joint without --grid keeps the scenario's start value. Prints the ranked table (markdown) and the
scenario's own start's line; exit 0, 1 when nothing is feasible, 2 on bad arguments.
"""
import argparse
import copy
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
sys.path.insert(0, os.path.join(HERE, "report"))
from recording_report.parameters import default_number  # noqa: E402  (config/parameters.json)

# A scenario key's declared default, for a file that does not set it (teleop-params --json).
DEFAULT_TIME_STEP_S = default_number("scenario", "", "time_step_s")
DEFAULT_START_DELAY_S = default_number("scenario", "", "start_delay_s")
QUANTITY = {"joint_volume": "joint_four_distance_m", "obstacle": "obstacle_distance_m",
            "joint_limit": "constrained_joint_rad"}


def joint_grid(text, joints, letter):
    """'q3=-120:120:30' -> (2, [-120, -90, ..., 120]): a joint (letter and 1..joints) and its
    values in degrees, FROM to TO in steps of STEP."""
    try:
        name, spec = text.split("=")
        joint = int(name.strip().lstrip(letter)) - 1
        lo, hi, step = (float(v) for v in spec.split(":"))
    except ValueError:
        raise argparse.ArgumentTypeError(f"'{text}': expected {letter}N=FROM:TO:STEP (degrees)")
    if not 0 <= joint < joints or step <= 0 or hi < lo:
        raise argparse.ArgumentTypeError(f"'{text}': joint 1..{joints}, STEP > 0, TO >= FROM")
    return joint, steps(lo, hi, step)


def steps(lo, hi, step):
    """lo, lo + step, ... up to hi (included when a whole number of steps away)."""
    count = int(math.floor((hi - lo) / step + 1e-9)) + 1
    return [round(lo + k * step, 6) for k in range(count)]


def grid_starts(base, grid, also=()):
    """Every start of the grid around `base`: each joint of `grid` ((joint, values) pairs) takes each
    of its values, the others keep base's; then base and each start of `also`, unless already in."""
    axes = [[v] for v in base]
    for joint, values in grid:
        axes[joint] = values
    starts = list(itertools.product(*axes))
    for own in (tuple(base), *(tuple(a) for a in also)):
        if own not in starts:
            starts.append(own)
    return starts


def add_run_arguments(parser):
    """The options of both searches (this one, ch6_slave_start_search.py) on what they run and report."""
    parser.add_argument("--top", type=int, default=10)
    parser.add_argument("--offline", default=os.path.join(ROOT, "build", "bin", "teleop-master-offline"))
    parser.add_argument("--json", help="write every start's metrics here")


def offline_missing(args, tool):
    """True, and says so, when the --offline chain is not built: the search cannot run (exit 2)."""
    if os.path.exists(args.offline):
        return False
    print(f"{tool}: {args.offline} not built (deploy/build.sh)", file=sys.stderr)
    return True


def parse_grid(text):
    """A grid of the WAM's seven joints: 'q3=-120:120:30'."""
    return joint_grid(text, 7, "q")


def depth_range(text):
    """'2:20:6' [mm] -> [2, 8, 14, 20]."""
    try:
        lo, hi, step = (float(v) for v in text.split(":"))
    except ValueError:
        raise argparse.ArgumentTypeError(f"'{text}': expected FROM:TO:STEP [mm]")
    if lo <= 0 or step <= 0 or hi < lo:
        raise argparse.ArgumentTypeError(f"'{text}': 0 < FROM <= TO, STEP > 0")
    return steps(lo, hi, step)


def fibonacci_directions(count):
    """`count` unit vectors spread evenly on the sphere, those pointing to +X (n_x > 0) kept."""
    out = []
    golden = math.pi * (3.0 - math.sqrt(5.0))
    for k in range(count):
        z = 1.0 - 2.0 * (k + 0.5) / count
        r = math.sqrt(max(0.0, 1.0 - z * z))
        n = (r * math.cos(golden * k), r * math.sin(golden * k), z)
        if n[0] > 1e-9:
            out.append(n)
    return out


def parse_setting(text):
    """'joint_volume.gain=1e4,1e5' -> ('joint_volume.gain', [10000.0, 100000.0])."""
    try:
        key, values = text.split("=")
        numbers = [float(v) for v in values.split(",")]
    except ValueError:
        raise argparse.ArgumentTypeError(f"'{text}': expected KEY=V1,V2,... (numbers)")
    if not key.strip() or not numbers:
        raise argparse.ArgumentTypeError(f"'{text}': expected KEY=V1,V2,...")
    return key.strip(), numbers


def with_setting(document, dotted, value, what, must_exist=True):
    """A copy of a parsed YAML file with one (dotted) key set; the key must exist in it unless
    must_exist is False (a scenario key left at its default; the offline tool checks the name)."""
    out = copy.deepcopy(document)
    node, parts = out, dotted.split(".")
    for part in parts[:-1]:
        if not isinstance(node.get(part), dict):
            raise KeyError(f"--set {dotted}: {what} has no section '{part}'")
        node = node[part]
    if must_exist and parts[-1] not in node:
        raise KeyError(f"--set {dotted}: {what} has no key '{parts[-1]}'")
    node[parts[-1]] = value
    return out


def run_offline(exe, scenario, start_deg, out, centre_offset=None, constraints=None):
    """master_desired.csv rows of one offline run and the obstacle centre it used (None: the file's)."""
    cmd = [exe, "--scenario", scenario, "--out", out, "--initial-deg", ",".join(f"{v:g}" for v in start_deg)]
    if constraints:
        cmd += ["--constraints", constraints]
    if centre_offset is not None:
        cmd += ["--obstacle-centre-from-start", ",".join(f"{v:.6f}" for v in centre_offset)]
    done = subprocess.run(cmd, check=True, capture_output=True, text=True)
    centre = None
    for text in done.stdout.splitlines():
        if text.startswith("obstacle centre:"):
            centre = [float(v) for v in text.split(":", 1)[1].split(",")]
    with open(out, newline="") as f:
        return list(csv.DictReader(f)), centre


def judge(rows, constraint, threshold, hold_steps, motion_steps, time_step_s, args):
    """Metrics and feasibility of one run (rows of master_desired.csv, one per time_step_s)."""
    col = QUANTITY[constraint]
    value = [float(r[col]) for r in rows]
    error = [float(r["position_error_m"]) for r in rows]
    active = [r["active_constraint"] != "none" for r in rows]
    sigma = [float(r["min_singular_value"]) for r in rows]
    ext = [float(r["extended_min_singular_value"]) for r in rows]
    step = [float(r["ee_step_m"]) for r in rows]
    joint_step = [float(r["joint_step_max_rad"]) for r in rows]
    first = next((k for k, a in enumerate(active) if a), None)
    m = {"start_sigma": sigma[0], "first_active_s": None if first is None else (first - hold_steps) * time_step_s,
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
    if constraint == "joint_volume":
        at = error[first] if first is not None else None
        m["shape"] = (error[-1] / at) if at else float("inf")
    elif constraint == "joint_limit":
        before = max(error[:first]) if first else 0.0
        m["shape"] = (error[-1] / before) if before else float("inf")
    else:
        m["start_distance_mm"] = value[0] * 1e3
        m["final_distance_mm"] = value[-1] * 1e3
        m["shape"] = (max(error) + abs(value[-1] - threshold)) * 1e3 / 10.0
        if value[0] >= threshold:
            problems.append("starts outside the sphere")
        out = next((k for k, v in enumerate(value) if v >= threshold - 0.002), None)
        if out is None:
            problems.append("never reaches the threshold")
        else:
            m["out_s"] = (out - hold_steps) * time_step_s
            pitch = [math.degrees(float(r["constrained_joint_rad"])) for r in rows[out:]]
            m["max_pitch_out_deg"] = max(pitch)
            if min(value[out:]) < threshold - 0.002:
                problems.append("back into the sphere")
            if abs(value[-1] - threshold) * 1e3 > args.held_mm:
                problems.append("not held at the threshold")
            if m["max_pitch_out_deg"] > args.max_pitch_deg:
                problems.append(f"pitch {m['max_pitch_out_deg']:.0f} deg")
    m["problems"] = problems
    return m


def worst(metrics):
    """One candidate judged in several scenarios: every problem, the worst shape and error."""
    if len(metrics) == 1:
        return metrics[0]
    m = {"per_scenario": metrics, "problems": sorted({p for x in metrics for p in x["problems"]})}
    for key, pick in (("shape", max), ("max_error_mm", max), ("end_error_mm", max), ("start_sigma", min),
                      ("active_sigma", min), ("max_joint_step_deg", max), ("max_pitch_out_deg", max)):
        values = [x[key] for x in metrics if x.get(key) is not None]
        m[key] = pick(values) if values else None
    m["first_active_s"] = metrics[0].get("first_active_s")
    m["final_distance_mm"] = [x.get("final_distance_mm") for x in metrics]
    return m


def main(argv):
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--scenario", required=True, action="append",
                        help="scenario file (repeatable: judged together, same start and centre)")
    parser.add_argument("--grid", action="append", type=parse_grid, default=[],
                        help="qN=FROM:TO:STEP in degrees (repeatable); other joints keep the scenario's start")
    parser.add_argument("--centre-depth", type=depth_range,
                        help="obstacle only: FROM:TO:STEP [mm], how deep inside the sphere the point starts")
    parser.add_argument("--centre-directions", type=int, default=60,
                        help="with --centre-depth: directions spread on the sphere (those with n_x > 0 tried)")
    parser.add_argument("--set", action="append", type=parse_setting, default=[], dest="settings",
                        help="KEY=V1,V2,... (repeatable): a constraints-file key (dotted) or scenario.KEY, each value tried")
    add_run_arguments(parser)
    parser.add_argument("--min-start-sigma", type=float, default=0.05)
    parser.add_argument("--min-active-sigma", type=float, default=0.05)
    parser.add_argument("--held-mm", type=float, default=5.0,
                        help="obstacle: the distance at the end within this of the threshold [mm]")
    parser.add_argument("--max-pitch-deg", type=float, default=15.0,
                        help="obstacle: the shoulder pitch once the point is out at most this [deg] (the seed's 15)")
    parser.add_argument("--constraints", default=os.path.join(ROOT, "config", "master", "wam_constraints.yaml"))
    args = parser.parse_args(argv)
    if offline_missing(args, "ch6_start_search"):
        return 2
    scenarios = []
    for path in args.scenario:
        with open(path) as f:
            scenarios.append(yaml.safe_load(f))
    constraints = {{"jvlc": "joint_volume", "jla": "joint_limit"}.get(x["constraint"], x["constraint"]) for x in scenarios}
    constraint = constraints.pop()
    if constraints or constraint not in QUANTITY:
        print(f"ch6_start_search: {', '.join(args.scenario)}: constraint(s) {', '.join(x['constraint'] for x in scenarios)}: "
              "one constraint with a search expected", file=sys.stderr)
        return 2
    if args.centre_depth and constraint != "obstacle":
        print("ch6_start_search: --centre-depth places the obstacle: an obstacle scenario expected", file=sys.stderr)
        return 2
    with open(args.constraints) as f:
        params = yaml.safe_load(f)
    threshold = {"joint_volume": lambda p: p["joint_volume"]["radius"],
                 "obstacle": lambda p: p["obstacle"]["radius"],
                 "joint_limit": lambda p: math.radians(p["joint_limit"]["limit_deg"])}[constraint](params)
    # No start in the scenario: the master robot file's initial pose, as the station would take.
    base = scenarios[0].get("master_initial_deg")
    if not base:
        with open(os.path.join(ROOT, "config", "robots", "wam.yaml")) as f:
            base = yaml.safe_load(f)["initial_deg"]
    starts = grid_starts(base, args.grid)
    # (depth [mm], centre - avoiding point at the start [m]); (None, None): the file's centre.
    offsets = [(None, None)]
    if args.centre_depth:
        offsets += [(depth, tuple((threshold - depth * 1e-3) * c for c in n))
                    for depth in args.centre_depth for n in fibonacci_directions(args.centre_directions)]
    settings = [{}] + [dict(zip((k for k, _ in args.settings), combo))
                       for combo in itertools.product(*(values for _, values in args.settings))] if args.settings else [{}]
    candidates = [(start, offset, k) for start in starts for offset in offsets for k in range(len(settings))]
    results = []
    with tempfile.TemporaryDirectory() as tmp:
        out = os.path.join(tmp, "run.csv")
        # One set of files per combination of --set values (the files' own: the given paths).
        files = []
        try:
            for k, setting in enumerate(settings):
                if not setting:
                    files.append((args.constraints, list(args.scenario), scenarios))
                    continue
                doc, docs = params, list(scenarios)
                for key, value in setting.items():
                    if key.startswith("scenario."):
                        docs = [with_setting(d, key[len("scenario."):], value, path, False) for d, path in zip(docs, args.scenario)]
                    else:
                        doc = with_setting(doc, key, value, args.constraints)
                paths = []
                for i, d in enumerate(docs):
                    paths.append(os.path.join(tmp, f"scenario_{k}_{i}.yaml"))
                    with open(paths[-1], "w") as f:
                        yaml.safe_dump(d, f)
                constraints_path = os.path.join(tmp, f"constraints_{k}.yaml")
                with open(constraints_path, "w") as f:
                    yaml.safe_dump(doc, f)
                files.append((constraints_path, paths, docs))
        except KeyError as e:
            print(f"ch6_start_search: {e.args[0]}", file=sys.stderr)
            return 2
        for n, (start, (depth, offset), k) in enumerate(candidates, 1):
            if n % 100 == 0:
                print(f"ch6_start_search: {n}/{len(candidates)} candidates", file=sys.stderr)
            metrics, centre, refused = [], None, None
            constraints_path, paths, docs = files[k]
            for path, scenario in zip(paths, docs):
                time_step_s = float(scenario.get("time_step_s", DEFAULT_TIME_STEP_S))
                hold_steps = int(round(float(scenario.get("start_delay_s", DEFAULT_START_DELAY_S)) / time_step_s))
                motion_steps = int(round(sum(s["duration_s"] for s in scenario["trajectory"]) / time_step_s))
                try:
                    rows, centre = run_offline(args.offline, path, start, out, offset, constraints_path)
                except subprocess.CalledProcessError as e:
                    refused = "refused: " + e.stderr.strip()[:80]
                    break
                metrics.append(judge(rows, constraint, threshold, hold_steps, motion_steps, time_step_s, args))
            m = {"problems": [refused]} if refused else worst(metrics)
            m["start_deg"] = list(start)
            if settings[k]:
                m["settings"] = settings[k]
            if offset is not None:
                m["centre_base"] = centre
                m["start_depth_mm"] = depth
            results.append(m)
    feasible = sorted((r for r in results if not r["problems"]), key=lambda r: r["shape"])
    own = next(r for r in results if r["start_deg"] == list(base) and "centre_base" not in r and "settings" not in r)

    def num(r, key, fmt):
        v = r.get(key)
        return "n/a" if v is None else format(v, fmt)

    def line(r):
        centre = "" if not args.centre_depth else (
            f" {', '.join(f'{v:.4f}' for v in r['centre_base'])} ({r['start_depth_mm']:g} mm in) |"
            if "centre_base" in r else " the file's |")
        if args.settings:
            centre += (" " + ", ".join(f"{k} {v:g}" for k, v in r["settings"].items()) + " |") if "settings" in r else " the files' |"
        return (f"| {', '.join(f'{v:g}' for v in r['start_deg'])} |{centre} {num(r, 'start_sigma', '.3f')} | "
                f"{num(r, 'first_active_s', '.2f')} | {num(r, 'active_sigma', '.3f')} | "
                f"{num(r, 'max_error_mm', '.1f')} | {num(r, 'end_error_mm', '.1f')} | {num(r, 'max_joint_step_deg', '.2f')} | "
                f"{num(r, 'shape', '.2f')} | {'; '.join(r['problems']) or 'feasible'} |")
    names = ", ".join(x["name"] for x in scenarios)
    print(f"{names}: {len(results)} candidates, {len(feasible)} feasible ({constraint}, threshold {threshold:g})")
    centre_head = (" obstacle centre [m] |", "---|") if args.centre_depth else ("", "")
    if args.settings:
        centre_head = (centre_head[0] + " settings |", centre_head[1] + "---|")
    print(f"| start [deg] |{centre_head[0]} start sigma | first active [s] | ext. sigma active | max err [mm] | "
          "end err [mm] | largest joint step [deg/cycle] | shape | verdict |")
    print(f"|---|{centre_head[1]}---|---|---|---|---|---|---|---|")
    for r in feasible[:args.top]:
        print(line(r))
    print(line(own) + " (the scenario's start)")
    if args.json:
        with open(args.json, "w") as f:
            json.dump({"scenarios": args.scenario, "constraint": constraint, "threshold": threshold,
                       "criteria": {"min_start_sigma": args.min_start_sigma, "min_active_sigma": args.min_active_sigma,
                                    "held_mm": args.held_mm, "max_pitch_deg": args.max_pitch_deg},
                       "results": results}, f, indent=1)
    return 0 if feasible else 1


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
