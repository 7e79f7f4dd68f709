#!/usr/bin/python3
"""The wall-contact benchmark's figure (docs/bilateral.md): for each round-trip delay, the slave's
position against the wall and the force at the operator's hand over time, with the passivity
controllers off and on, from the time series of `teleop-bilateral-wall --csv-dir DIR`.

Usage: plot_wall.py DIR OUT.png     (DIR holds wall_<delay>ms_<off|on>.csv)
Exit 0, 1 when DIR holds no run, 2 on bad arguments."""
import argparse
import csv
import glob
import os
import re
import sys

from wall_figure import plot_runs


def read(path):
    with open(path, newline="") as f:
        rows = list(csv.DictReader(f))
    return {key: [float(r[key]) for r in rows] for key in rows[0]} if rows else None


def main(argv):
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("dir")
    parser.add_argument("out")
    args = parser.parse_args(argv)
    runs = {}
    for path in glob.glob(os.path.join(args.dir, "wall_*ms_*.csv")):
        m = re.match(r"wall_(\d+)ms_(on|off)\.csv$", os.path.basename(path))
        if m:
            run = read(path)
            # An empty file still gets its delay's column, left empty.
            runs[(int(m.group(1)), m.group(2))] = None if run is None else (
                run["t_s"], [1e3 * x for x in run["slave_x_m"]], run["t_s"], run["operator_force_n"])
    if not plot_runs(runs, args.out, "wall contact through the bilateral loop model (teleop-bilateral-wall)",
                     "slave position [mm] (wall at 0)", "force at the operator's hand [N]"):
        print(f"plot_wall: no wall_<delay>ms_<off|on>.csv in {args.dir}", file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
