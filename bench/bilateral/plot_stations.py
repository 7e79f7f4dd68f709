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

from wall_figure import plot_runs

WALL_X = 1.4459  # the contact scenario's wall, slave base frame [m]


def columns(path, keys):
    with open(path, newline="") as f:
        rows = sorted(csv.DictReader(f), key=lambda r: int(r["t_ns"]))
    return {k: [int(r[k]) if k == "t_ns" else float(r[k]) for r in rows] for k in keys}


def series(folder, wall_x):
    """(t [s], slave EE x [mm] from the wall, t [s], force at the hand [N]) of one run folder, t = 0
    at its first sample."""
    slave = columns(os.path.join(folder, "slave_ee.csv"), ("t_ns", "x"))
    master = columns(os.path.join(folder, "master_desired.csv"), ("t_ns", "displayed_fx"))
    t0 = min(slave["t_ns"][0], master["t_ns"][0])
    return ([(t - t0) * 1e-9 for t in slave["t_ns"]], [1e3 * (x - wall_x) for x in slave["x"]],
            [(t - t0) * 1e-9 for t in master["t_ns"]], master["displayed_fx"])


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
            runs[(int(m.group(1)), m.group(2))] = series(folder, args.wall_x)
    if not plot_runs(runs, args.out, args.title, "slave EE x [mm] (wall at 0)", "force at the operator's hand, x [N]"):
        print(f"plot_stations: no rtt<delay>ms_<off|on>/ run in {args.dir}", file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
