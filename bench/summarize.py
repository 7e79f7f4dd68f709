#!/usr/bin/python3
"""Turns Google Benchmark JSON into bench/results/latest.json and latest.md.

Benchmarks are named "<case>/project" and "<case>/kdl"; each case becomes one row
{"name", "project_ns", "kdl_ns", ...} with the median CPU time per call over the repetitions,
the KDL/project ratio, and the success-rate counters where the case has them.
Other parts (the end-to-end latency, added later) are passed in as JSON files with
--part NAME=FILE and stored under their NAME (e.g. "latency"); a missing part is null.
"""
import argparse
import datetime
import json
import os
import platform
import subprocess
import sys

sys.path.insert(0, os.path.dirname(os.path.realpath(__file__)))
import targets  # noqa: E402  (bench/targets.py: the issue-13 targets, met or missed)

COUNTERS = ("success_rate", "mean_iterations", "in_limits_rate", "max_position_error_m")
# Targets the benchmarks are judged against (docs/benchmarks.md).
SPEEDUP_TARGET = 2.0
CYCLE_TARGET_NS = 10_000.0


def machine():
    info = {"cpu_model": None, "cores": os.cpu_count(), "kernel": platform.release()}
    try:
        out = subprocess.run(["lscpu"], capture_output=True, text=True, check=True).stdout
        for line in out.splitlines():
            key, _, value = line.partition(":")
            if key.strip() == "Model name":
                info["cpu_model"] = value.strip()
    except (OSError, subprocess.CalledProcessError):
        pass
    return info


def to_ns(value, unit):
    return value * {"ns": 1.0, "us": 1e3, "ms": 1e6, "s": 1e9}[unit]


def load_runs(path):
    with open(path) as f:
        data = json.load(f)
    runs = {}
    for b in data["benchmarks"]:
        # With repetitions keep the median aggregate; without, the single iteration run.
        if b.get("run_type") == "aggregate" and b.get("aggregate_name") != "median":
            continue
        name = b.get("run_name", b["name"])
        if b.get("run_type") == "iteration" and name in runs:
            continue
        runs[name] = b
    return data.get("context", {}), runs


def build_rows(runs):
    cases = {}
    for name, b in runs.items():
        case, _, side = name.rpartition("/")
        if side not in ("project", "kdl"):
            continue
        row = cases.setdefault(case, {"name": case, "project_ns": None, "kdl_ns": None})
        row[f"{side}_ns"] = round(to_ns(b["cpu_time"], b["time_unit"]), 1)
        row[f"{side}_what"] = b.get("label", "")
        for counter in COUNTERS:
            if counter in b:
                row[f"{side}_{counter}"] = round(b[counter], 6)
    rows = []
    for case in cases.values():
        if case["project_ns"] and case["kdl_ns"]:
            case["kdl_over_project"] = round(case["kdl_ns"] / case["project_ns"], 2)
        rows.append(case)
    return rows


def fmt_ns(ns):
    if ns is None:
        return "—"
    return f"{ns / 1000:.2f} µs" if ns >= 1000 else f"{ns:.0f} ns"


def fmt_rate(row, side):
    rate = row.get(f"{side}_success_rate")
    return "" if rate is None else f" ({100 * rate:.1f}%)"


def verdict(row):
    if row["name"].startswith("cycle/") and row["project_ns"] is not None:
        ok = row["project_ns"] < CYCLE_TARGET_NS
        return f"{'met' if ok else 'MISSED'}: cycle < 10 µs"
    ratio = row.get("kdl_over_project")
    if ratio is None:
        return "no pair"
    return f"{'met' if ratio >= SPEEDUP_TARGET else 'MISSED'}: ≥ 2x"


def cell(text):
    return str(text).replace("|", "\\|")


def markdown(summary):
    m = summary["machine"]
    lines = [
        "# Kinematics benchmarks: project vs Orocos KDL",
        "",
        f"Date: {summary['date']}. Machine: {m['cpu_model']}, {m['cores']} cores "
        f"(kernel {m['kernel']}). Time per call: {summary['time_measure']}.",
        f"Command: `{summary['command']}`.",
        "",
        "Success = |[p_d - p; 0.5 rotvec]| <= 1e-4 m at the end of the call, judged the same way for "
        "both sides; in parentheses after the time. Ratio = KDL time / project time.",
        "",
        "| case | project | KDL | ratio | target | project measures | KDL measures |",
        "|---|---|---|---|---|---|---|",
    ]
    for r in summary["kinematics"]:
        ratio = r.get("kdl_over_project")
        lines.append(
            f"| {r['name']} | {fmt_ns(r['project_ns'])}{fmt_rate(r, 'project')} | "
            f"{fmt_ns(r['kdl_ns'])}{fmt_rate(r, 'kdl')} | {'' if ratio is None else f'{ratio:.2f}x'} | "
            f"{verdict(r)} | {cell(r.get('project_what', ''))} | {cell(r.get('kdl_what', ''))} |")
    lines.append("")
    lines += targets.markdown(summary["targets"])
    for name, part in summary.items():
        if name in ("kinematics", "machine", "date", "command", "time_measure", "source", "targets"):
            continue
        lines.append(f"## {name}")
        lines.append("")
        lines.append("not measured in this run" if part is None else f"```json\n{json.dumps(part, indent=2)}\n```")
        lines.append("")
    return "\n".join(lines)


def main():
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--kinematics", required=True, help="Google Benchmark JSON output")
    parser.add_argument("--part", action="append", default=[], metavar="NAME=FILE",
                        help="another result part to include under NAME (e.g. latency=results/latency.json)")
    parser.add_argument("--expect-part", action="append", default=["latency"], metavar="NAME",
                        help="part names stored as null when not given (default: latency)")
    parser.add_argument("--command", default="bench/run.sh")
    parser.add_argument("--out-json", required=True)
    parser.add_argument("--out-md", required=True)
    args = parser.parse_args()

    context, runs = load_runs(args.kinematics)
    repetitions = max((b.get("repetitions", 1) for b in runs.values()), default=1)
    summary = {
        "date": context.get("date", datetime.datetime.now().isoformat()),
        "machine": machine(),
        "command": args.command,
        "time_measure": f"median CPU time of {repetitions} repetitions [ns]" if repetitions > 1
        else "CPU time [ns]",
        "source": os.path.basename(args.kinematics),
        "kinematics": build_rows(runs),
    }
    for name in args.expect_part:
        summary.setdefault(name, None)
    for spec in args.part:
        name, _, path = spec.partition("=")
        with open(path) as f:
            summary[name] = json.load(f)
    summary["targets"] = targets.targets(summary["kinematics"], summary.get("latency"))
    with open(args.out_json, "w") as f:
        json.dump(summary, f, indent=2)
        f.write("\n")
    with open(args.out_md, "w") as f:
        f.write(markdown(summary))
        f.write("\n")


if __name__ == "__main__":
    main()
