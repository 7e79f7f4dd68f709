#!/usr/bin/python3
"""The stations' wall benchmark as a figure (docs/bilateral.md): for each round-trip delay, the
slave EE's position against the wall and the force at the operator's hand over time, with the
passivity controllers off and on, from the run folders of `bench/bilateral/stations_wall.py --out DIR`.

Usage: plot_stations.py DIR OUT.png [--wall-x X] [--title TEXT]
  (DIR holds rtt<delay>ms_<off|on>/ with slave_ee.csv and master_desired.csv)
Exit 0, 1 when DIR holds no run, 2 on bad arguments."""
import argparse
import csv
import os
import re
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

WALL_X = 1.4459  # the contact scenario's wall, slave base frame [m]


def columns(path, keys):
    with open(path, newline="") as f:
        rows = sorted(csv.DictReader(f), key=lambda r: int(r["t_ns"]))
    return {k: [int(r[k]) if k == "t_ns" else float(r[k]) for r in rows] for k in keys}


def main(argv):
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0],
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("dir", help="stations_wall.py's --out folder")
    parser.add_argument("out", help="the PNG to write")
    parser.add_argument("--wall-x", type=float, default=WALL_X, help=f"the wall's x [m] (default {WALL_X})")
    parser.add_argument("--title", default="wall contact through the three stations (stations_wall.py)")
    args = parser.parse_args(argv)
    runs = {}
    for name in os.listdir(args.dir) if os.path.isdir(args.dir) else []:
        m = re.match(r"rtt(\d+)ms_(on|off)$", name)
        folder = os.path.join(args.dir, name)
        if m and os.path.exists(os.path.join(folder, "slave_ee.csv")):
            runs[(int(m.group(1)), m.group(2))] = folder
    delays = sorted({d for d, _ in runs})
    if not delays:
        print(f"plot_stations: no rtt<delay>ms_<off|on>/ run in {args.dir}", file=sys.stderr)
        return 1
    fig, axes = plt.subplots(2, len(delays), figsize=(4 * len(delays), 6), sharex=True, squeeze=False)
    for col, delay in enumerate(delays):
        for mode, colour in (("off", "tab:red"), ("on", "tab:blue")):
            folder = runs.get((delay, mode))
            if not folder:
                continue
            slave = columns(os.path.join(folder, "slave_ee.csv"), ("t_ns", "x"))
            master = columns(os.path.join(folder, "master_desired.csv"), ("t_ns", "displayed_fx"))
            t0 = min(slave["t_ns"][0], master["t_ns"][0])
            label = f"passivity {mode}"
            axes[0][col].plot([(t - t0) * 1e-9 for t in slave["t_ns"]],
                              [1e3 * (x - args.wall_x) for x in slave["x"]], colour, lw=0.8, label=label)
            axes[1][col].plot([(t - t0) * 1e-9 for t in master["t_ns"]], master["displayed_fx"], colour, lw=0.8,
                              label=label)
        axes[0][col].axhline(0.0, color="k", lw=0.6, ls="--")
        axes[0][col].set_title(f"round trip {delay} ms")
        axes[0][col].set_ylabel("slave EE x [mm] (wall at 0)")
        axes[1][col].set_ylabel("force at the operator's hand, x [N]")
        axes[1][col].set_xlabel("t [s]")
        axes[0][col].legend(fontsize=7)
    fig.suptitle(args.title)
    fig.tight_layout()
    fig.savefig(args.out, dpi=80)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
