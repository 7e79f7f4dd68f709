#!/usr/bin/python3
"""The chapter 6 table and figures from several runs (teleop-launch folders with teleop-report's
summary.json). Prints one markdown table, next to what the seed reports; with --figures DIR writes
one PNG per run with the seed's panels: EE error over time, the constrained quantity against its
threshold, the EE path (desired and actual), and the Titan's EE error at matched times, each
labelled with the seed figure it corresponds to.

A stalled run (the master's scenario fell behind the wall clock: recording_report/master_clock.py)
is refused: no row, no figure, exit 3 naming it. --check-quiet RUN_DIR... only checks that
(deploy/run_scenarios.sh runs a stalled scenario again).

Usage: scenario_results.py [--figures DIR] RUN_DIR... > table.md
       scenario_results.py --check-quiet RUN_DIR...
"""
import argparse
import json
import math
import os
import sys

import numpy as np

HERE = os.path.dirname(os.path.realpath(__file__))
sys.path.insert(0, os.path.join(HERE, "report"))

from recording_report.master_clock import master_clock  # noqa: E402

STALLED_EXIT = 3

# What the seed says of each experiment (chapter 6), for the side-by-side column, and which of its
# figures each panel corresponds to: (path, EE error, constraint, Titan path, Titan error).
SEED = {
    "jla_plus_y": ("+Y 5 cm/s: error grows while q2 approaches -30 deg, changes direction suddenly "
                   "when the lock takes over, then stays near zero; JLA rejected for that jolt",
                   ("6.2", "6.3", "6.4", None, None)),
    "jla_minus_x": ("-X 5 cm/s: as +Y, a drastic change of the error within a short time",
                    ("6.5", "6.6", "(6.4 for +Y)", None, None)),
    "obstacle_plus_z": ("+Z 4 cm/s: starts inside the sphere, distance rises to the threshold and is "
                        "held; error starts higher and decays asymptotically to zero, no drastic change",
                        ("6.8", "6.9", "6.10", None, None)),
    "obstacle_plus_y": ("+Y 5 cm/s: error varies smoothly; distance slowly approaches the threshold",
                        ("6.11", "6.12", "6.13", None, None)),
    # The seed simulated the Titan kinematically with lambda 3.5 for every trajectory: its Titan
    # figures are labelled on the titan_kinematic_* runs (like for like); the runs on the
    # deployment's lagged (30 ms servo) sim driver are labelled "lagged", with no seed figure.
    "jvlc_plus_z": ("+Z 5 cm/s: WAM error a little higher than obstacle, initial offset then catches up; "
                    "joint four reaches the sphere and stays on it; Titan max error 0.5 mm",
                    ("6.15", "6.16", "6.19", "lagged", "lagged")),
    "jvlc_plus_x": ("+X 5 cm/s: error increases, then constant; Titan error very small",
                    ("6.20", "6.21", "6.23", "lagged", "lagged")),
    "titan_dls_plus_z": ("Titan DLS 3.5, +Z 4 cm/s: error peaks early, then decreases slowly, smooth "
                         "(the seed's is kinematic: titan_kinematic_plus_z)",
                         (None, None, None, "lagged", "lagged")),
    "titan_dls_xz": ("Titan DLS 3.5, -X +Z 4 cm/s: as above (the seed's is kinematic: titan_kinematic_xz)",
                     (None, None, None, "lagged", "lagged")),
    "titan_kinematic_plus_z": ("Titan DLS 3.5, +Z 4 cm/s, kinematic: error peaks early, then decreases slowly, "
                               "smooth", (None, None, None, None, "6.24")),
    "titan_kinematic_xz": ("Titan DLS 3.5, -X +Z 4 cm/s, kinematic: as above", (None, None, None, None, "6.25")),
    "titan_kinematic_lambda35": ("Titan under JVLC +Z, kinematic simulation, DLS 3.5: max 0.5 mm",
                                 (None, None, None, "6.17", "6.18")),
    "titan_kinematic_lambdasq35": ("as above, 3.5 read as lambda^2", (None, None, None, "6.17", "6.18")),
    "titan_kinematic_jvlc_plus_x": ("Titan under JVLC +X, kinematic simulation, DLS 3.5: error very small",
                                    (None, None, None, "6.22", None)),
    "demo": ("(not in the seed)", (None, None, None, None, None)),
}

CONSTRAINT = {  # name in master_desired.csv -> (column, threshold key, unit scale, unit)
    "joint_limit": ("constrained_joint_rad", 180.0 / math.pi, "deg"),
    "obstacle": ("obstacle_distance_m", 1e3, "mm"),
    "joint_volume": ("joint_four_distance_m", 1e3, "mm"),
}


def mm(value):
    return "n/a" if value is None else f"{value * 1e3:.2f}"


def read_desired(run):
    path = os.path.join(run, "master_desired.csv")
    data = np.genfromtxt(path, delimiter=",", names=True, dtype=None, encoding=None)
    return data[np.argsort(data["t_ns"], kind="stable")]


def constraint_facts(summary, desired):
    """The active constraint's quantity over the run: threshold, when it first switched in, how
    far it strayed from the threshold once reached, and the extended Jacobian while it was active."""
    name = summary.get("constraints", {}).get("active", "none")
    if name not in CONSTRAINT:
        return None
    column, scale, unit = CONSTRAINT[name]
    c = summary["constraints"].get(name, {})
    threshold = c.get("threshold")
    value = desired[column]
    t = (desired["t_ns"] - desired["t_ns"][0]) * 1e-9
    active = desired["active_constraint"] != "none"
    facts = {"name": name, "unit": unit, "scale": scale, "threshold": threshold, "t": t, "value": value,
             "active_steps": int(np.sum(active)), "steps": len(active)}
    facts["first_active_s"] = float(t[np.argmax(active)]) if active.any() else None
    if threshold is not None:
        # "Reached": within 2 mm of the sphere or 0.2 deg of the lock; "crossed": at or past it.
        if name in ("joint_volume", "obstacle"):
            reached, crossed = value >= threshold - 0.002, value >= threshold
            facts["near_text"] = "2 mm"
        else:
            reached, crossed = value <= threshold + math.radians(0.2), value <= threshold
            facts["near_text"] = "0.2 deg"
        if crossed.any():
            facts["crossed_s"] = float(t[np.argmax(crossed)])
        if reached.any():
            after = value[np.argmax(reached):]
            facts["reached_s"] = float(t[np.argmax(reached)])
            facts["after_min"], facts["after_max"] = float(np.min(after)), float(np.max(after))
    ext = desired["extended_min_singular_value"]
    facts["ext_sigma_active_min"] = float(np.min(ext[active])) if active.any() else None
    facts["ext_sigma_min"] = float(np.min(ext))
    return facts


def slave_series(run):
    """Titan EE error at matched times (slave EE vs the target of the command it followed)."""
    from recording_report.analysis import analyse
    from recording_report.recording import load_recording
    analysis = analyse(load_recording(run))
    s = analysis.series["slave"]
    return analysis, s["matched_t_s"], s["error"], s["actual"], s["target"]


def row(run, summary, desired):
    name = summary["scenario"]["name"]
    master = summary.get("master_tracking", {})
    slave = summary.get("slave_tracking", {})
    facts = constraint_facts(summary, desired)
    if facts:
        sc, u = facts["scale"], facts["unit"]
        first = "never" if facts["first_active_s"] is None else f"{facts['first_active_s']:.2f} s"
        held = ""
        if "after_min" in facts:
            crossed = f", at it {facts['crossed_s']:.2f} s" if "crossed_s" in facts else ", never at it"
            held = (f"; within {facts['near_text']} of it from {facts['reached_s']:.2f} s{crossed}; from then "
                    f"{facts['after_min'] * sc:.1f}..{facts['after_max'] * sc:.1f} {u}")
        constraint = (f"{facts['name']}: {np.min(facts['value']) * sc:.1f}..{np.max(facts['value']) * sc:.1f} {u}, "
                      f"threshold {facts['threshold'] * sc:.1f}; first active {first}{held}")
        sigma = "n/a" if facts["ext_sigma_active_min"] is None else f"{facts['ext_sigma_active_min']:.3f}"
    else:
        constraint, sigma = "none", "n/a"
    master_step = float(np.max(desired["ee_step_m"]))
    return (f"| {name} | {mm(master.get('max_m'))} / {mm(master.get('rms_m'))} | "
            f"{mm(slave.get('max_m'))} / {mm(slave.get('rms_m'))} | {constraint} | {sigma} | "
            f"{master_step * 1e3:.2f} | {SEED.get(name, ('', None))[0]} |")


def figure(run, summary, desired, out_dir):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    name = summary["scenario"]["name"]
    figs = SEED.get(name, ("", (None,) * 5))[1]
    t = (desired["t_ns"] - desired["t_ns"][0]) * 1e-9
    d = np.column_stack([desired["desired_x"], desired["desired_y"], desired["desired_z"]])
    a = np.column_stack([desired["actual_x"], desired["actual_y"], desired["actual_z"]])
    facts = constraint_facts(summary, desired)
    analysis, st, se, sa, stgt = slave_series(run)
    st = st - (desired["t_ns"][0] - analysis.t0_ns) * 1e-9

    def titled(text, seed):
        """A panel's title with its seed figure, or saying the run is lagged (not like for like)."""
        if seed == "lagged":
            return f"{text} (lagged: not like for like)"
        return f"{text} (seed Fig {seed})" if seed else text

    fig = plt.figure(figsize=(16, 8), dpi=60)
    grid = fig.add_gridspec(2, 6)  # top: the three series over time; bottom: the two paths
    fig.suptitle(f"{name}: {summary['scenario'].get('seed_reference') or ''}", fontsize=11)
    ax = fig.add_subplot(grid[0, 0:2])
    for i, axis in enumerate("xyz"):
        ax.plot(t, (d[:, i] - a[:, i]) * 1e3, label=f"e_{axis}")
    ax.plot(t, np.linalg.norm(d - a, axis=1) * 1e3, "k", lw=1, label="|e|")
    ax.set(xlabel="t [s]", ylabel="WAM EE error [mm]",
           title=f"WAM EE position error (seed Fig {figs[1]})" if figs[1] else "WAM EE position error")
    ax.legend(fontsize=7)
    ax.grid(alpha=0.3)

    ax = fig.add_subplot(grid[0, 2:4])
    if facts:
        sc, u = facts["scale"], facts["unit"]
        ax.plot(facts["t"], facts["value"] * sc, label=facts["name"])
        ax.axhline(facts["threshold"] * sc, color="r", ls="--", label="threshold")
        on = desired["active_constraint"] != "none"
        ax.fill_between(facts["t"], *ax.get_ylim(), where=on, color="orange", alpha=0.15, label="row active")
        label = {"joint_limit": "shoulder pitch q2", "obstacle": "|p_o - c| avoiding point to obstacle",
                 "joint_volume": "joint four to its centre"}[facts["name"]]
        ax.set(xlabel="t [s]", ylabel=f"{label} [{u}]",
               title=f"constrained quantity (seed Fig {figs[2]})" if figs[2] else "constrained quantity")
        ax.legend(fontsize=7)
    else:
        ax.text(0.5, 0.5, "no constraint", ha="center", transform=ax.transAxes)
    ax.grid(alpha=0.3)

    ax = fig.add_subplot(grid[1, 0:3], projection="3d")
    ax.plot(d[:, 0], d[:, 1], d[:, 2], "b--", label="desired")
    ax.plot(a[:, 0], a[:, 1], a[:, 2], "r", label="actual")
    ax.set(xlabel="x [m]", ylabel="y [m]", zlabel="z [m]",
           title=f"WAM EE path (seed Fig {figs[0]})" if figs[0] else "WAM EE path")
    ax.legend(fontsize=7)

    ax = fig.add_subplot(grid[0, 4:6])
    if len(se):
        for i, axis in enumerate("xyz"):
            ax.plot(st, se[:, i] * 1e3, label=f"e_{axis}")
        ax.plot(st, np.linalg.norm(se, axis=1) * 1e3, "k", lw=1, label="|e|")
        ax.legend(fontsize=7)
    ax.set(xlabel="t [s]", ylabel="Titan EE error [mm]", title=titled("Titan EE error at matched times", figs[4]))
    ax.grid(alpha=0.3)

    ax = fig.add_subplot(grid[1, 3:6], projection="3d")
    if len(sa):
        ax.plot(stgt[:, 0], stgt[:, 1], stgt[:, 2], "b--", label="commanded")
        ax.plot(sa[:, 0], sa[:, 1], sa[:, 2], "r", label="actual")
        ax.legend(fontsize=7)
    ax.set(xlabel="x [m]", ylabel="y [m]", zlabel="z [m]", title=titled("Titan EE path", figs[3]))
    fig.tight_layout()
    path = os.path.join(out_dir, f"{name}.png")
    fig.savefig(path)
    plt.close(fig)
    return path


def main(argv):
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("runs", nargs="+", help="run folders with report/summary.json")
    parser.add_argument("--figures", help="write one PNG per run into this folder")
    parser.add_argument("--check-quiet", action="store_true",
                        help="only check that every run is quiet (exit 0) or say which stalled (exit 3)")
    args = parser.parse_args(argv)
    stalled = []
    for run in args.runs:
        try:
            with open(os.path.join(run, "run.json")) as f:
                info = json.load(f)
            clock = master_clock(os.path.join(run, "master_joint_state.csv"), info["time_step_s"],
                                 info["engage_ns"], info["end_ns"])
        except (OSError, ValueError, KeyError) as e:
            print(f"scenario_results: {run}: {e}", file=sys.stderr)
            return 1
        if clock.stalled():
            stalled.append(run)
            print(f"scenario_results: {run}: a stalled run ({clock.describe()}): no row and no figure from it; "
                  "run it again on a quiet machine", file=sys.stderr)
    if stalled:
        return STALLED_EXIT
    if args.check_quiet:
        return 0
    print("| scenario | WAM max / RMS [mm] | Titan max / RMS at matched times [mm] | "
          "constraint (range, threshold, activation, held) | extended J smallest sigma while active | "
          "largest WAM EE step per cycle [mm] | seed |")
    print("|---|---|---|---|---|---|---|")
    if args.figures:
        os.makedirs(args.figures, exist_ok=True)
    for run in args.runs:
        path = os.path.join(run, "report", "summary.json")
        try:
            with open(path) as f:
                summary = json.load(f)
            desired = read_desired(run)
            print(row(run, summary, desired))
            if args.figures:
                figure(run, summary, desired, args.figures)
        except (OSError, ValueError, KeyError) as e:
            print(f"scenario_results: {run}: {e}", file=sys.stderr)
            return 1
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
