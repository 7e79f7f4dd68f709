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

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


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
            runs[(int(m.group(1)), m.group(2))] = read(path)
    delays = sorted({d for d, _ in runs})
    if not delays:
        print(f"plot_wall: no wall_<delay>ms_<off|on>.csv in {args.dir}", file=sys.stderr)
        return 1
    fig, axes = plt.subplots(2, len(delays), figsize=(4 * len(delays), 6), sharex=True, squeeze=False)
    for col, delay in enumerate(delays):
        for mode, colour in (("off", "tab:red"), ("on", "tab:blue")):
            run = runs.get((delay, mode))
            if not run:
                continue
            label = f"passivity {mode}"
            axes[0][col].plot(run["t_s"], [1e3 * x for x in run["slave_x_m"]], colour, lw=0.8, label=label)
            axes[1][col].plot(run["t_s"], run["operator_force_n"], colour, lw=0.8, label=label)
        axes[0][col].axhline(0.0, color="k", lw=0.6, ls="--")
        axes[0][col].set_title(f"round trip {delay} ms")
        axes[0][col].set_ylabel("slave position [mm] (wall at 0)")
        axes[1][col].set_ylabel("force at the operator's hand [N]")
        axes[1][col].set_xlabel("t [s]")
        axes[0][col].legend(fontsize=7)
    fig.suptitle("wall contact through the bilateral loop model (teleop-bilateral-wall)")
    fig.tight_layout()
    fig.savefig(args.out, dpi=80)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
