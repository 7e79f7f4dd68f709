#!/usr/bin/env python3
"""Summarizes bench/estop runs: for each run (NAME=DIR), console mode (fresh teleopctl per command,
or one teleopctl watch) and command (estop, reset), the time from the command's first write to
the LAST station's confirmation (the e-stop is in force everywhere only then), its distribution,
and how many commands were not confirmed. Also teleop-launch's own scripted commands, when a run
has any (run.json events with a "confirmation").

Usage: summarize.py --out-json FILE --out-md FILE [--command TEXT] NAME=DIR [NAME=DIR ...]
"""
import argparse
import json
import os
import platform
import sys
import time

sys.path.insert(0, os.path.join(os.path.dirname(os.path.realpath(__file__)), "..", "..", "tools", "report"))
from recording_report.percentile import percentile as percentile_of  # noqa: E402  the project's one rule


def percentile(values, fraction):
    return percentile_of(values, fraction) if values else None


def last_station_ms(outcome):
    """The last station's confirmation time [ms], or None when a station did not confirm."""
    if not outcome.get("confirmed"):
        return None
    return max(s["elapsed_ms"] for s in outcome["stations"])


def read_rounds(run_dir):
    path = os.path.join(run_dir, "estop_rounds.jsonl")
    outcomes = []
    if not os.path.exists(path):
        return outcomes
    with open(path) as f:
        for line in f:
            line = line.strip()
            if line.startswith("{"):
                outcomes.append(json.loads(line))
    return outcomes


def summarize_group(outcomes):
    times = [t for t in (last_station_ms(o) for o in outcomes) if t is not None]
    per_station = {}
    for o in outcomes:
        for s in o["stations"]:
            if s["state"] == "confirmed":
                per_station.setdefault(s["station"], []).append(s["elapsed_ms"])
    return {
        "commands": len(outcomes),
        "not_confirmed": len(outcomes) - len(times),
        "last_station_ms": {"p50": percentile(times, 0.5), "p95": percentile(times, 0.95),
                            "max": max(times) if times else None, "min": min(times) if times else None},
        "per_station_p50_ms": {k: percentile(v, 0.5) for k, v in sorted(per_station.items())},
        "writes_max": max((o.get("writes", 1) for o in outcomes), default=0),
    }


def fmt(value):
    return "-" if value is None else f"{value:.1f}"


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("runs", nargs="+", metavar="NAME=DIR")
    parser.add_argument("--out-json", required=True)
    parser.add_argument("--out-md", required=True)
    parser.add_argument("--command", default="bench/estop/run.sh")
    args = parser.parse_args()

    rows = []
    for item in args.runs:
        name, _, run_dir = item.partition("=")
        if not run_dir:
            parser.error(f"'{item}': expected NAME=DIR")
        outcomes = read_rounds(run_dir)
        if not outcomes:
            print(f"summarize.py: {run_dir}: no estop_rounds.jsonl (the run failed?)", file=sys.stderr)
        for mode in ("fresh", "watch"):
            for command in ("estop", "reset"):
                group = [o for o in outcomes if o.get("mode") == mode and o.get("command") == command]
                if group:
                    rows.append({"run": name, "mode": mode, "command": command, **summarize_group(group)})
    machine = {"host": platform.node(), "cpus": os.cpu_count(), "kernel": platform.release(),
               "load_1min": os.getloadavg()[0]}
    result = {"date": time.strftime("%Y-%m-%d %H:%M:%S %z"), "command": args.command, "machine": machine, "rows": rows}
    with open(args.out_json, "w") as f:
        json.dump(result, f, indent=2)
        f.write("\n")

    lines = ["# Operator command to the last station's confirmation", "",
             f"Measured {result['date']} with `{args.command}` on {machine['host']} ({machine['cpus']} CPUs, "
             f"kernel {machine['kernel']}, load {machine['load_1min']:.2f} at the end).", "",
             "Time from the console's first write to the last of master, mapper and slave reporting the command "
             "in its Status (an e-stop: reporting ESTOPPED). `fresh`: a new teleopctl per command (its "
             "participant must discover the stations, and on a secured deployment authenticate with each, first); "
             "`watch`: one `teleopctl watch` for every command.", "",
             "| run | console | command | n | not confirmed | last station p50 [ms] | p95 [ms] | max [ms] | "
             "per station p50 [ms] |",
             "|---|---|---|---|---|---|---|---|---|"]
    for r in rows:
        stations = ", ".join(f"{k} {fmt(v)}" for k, v in r["per_station_p50_ms"].items())
        lines.append(f"| {r['run']} | {r['mode']} | {r['command']} | {r['commands']} | {r['not_confirmed']} | "
                     f"{fmt(r['last_station_ms']['p50'])} | {fmt(r['last_station_ms']['p95'])} | "
                     f"{fmt(r['last_station_ms']['max'])} | {stations} |")
    with open(args.out_md, "w") as f:
        f.write("\n".join(lines) + "\n")
    print(f"summarize.py: wrote {args.out_json} and {args.out_md}", file=sys.stderr)
    return 0


if __name__ == "__main__":
    sys.exit(main())
