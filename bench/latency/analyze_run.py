#!/usr/bin/python3
"""Latency, losses and per-station cost of one teleop-launch run folder (docs/recordings.md).

- e2e: latency.csv (master sample time -> slave cycle that applied the command), rows whose
  master sample is at or after the engage.
- lost: within the applied window (first to last master sample the slave applied), master samples
  the slave never applied (`lost`), split into where they went: not turned into a command by the
  mapper (`mapper_skipped`), or commanded but not applied by the slave (`slave_skipped`); and the
  sequence gaps of each recorded stream (`dds_gaps_*`: samples that did not reach the recorder).
- hop latencies from status.csv (each station's last sample before a report, 10 Hz): mapper =
  master publish -> mapper; slave = mapper publish -> slave; slave source = master sample -> slave.
- cost per master sample: a station's CPU share (proc_sampler.py window) / achieved master rate.
"""
import argparse
import csv
import json
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.realpath(__file__)), "..", "..", "tools", "report"))
from recording_report.percentile import percentile  # noqa: E402


def summary_us(values_ns):
    if not values_ns:
        return {"count": 0, "p50_us": None, "p90_us": None, "p99_us": None, "max_us": None, "mean_us": None}
    return {"count": len(values_ns), "p50_us": percentile(values_ns, 0.5) / 1e3,
            "p90_us": percentile(values_ns, 0.9) / 1e3, "p99_us": percentile(values_ns, 0.99) / 1e3, "max_us": max(values_ns) / 1e3,
            "mean_us": sum(values_ns) / len(values_ns) / 1e3}


def read_rows(path):
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def seq_gaps(seqs):
    s = sorted(set(seqs))
    return (s[-1] - s[0] + 1 - len(s)) if s else 0


def main():
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("run_dir")
    parser.add_argument("--procs", help="proc_sampler.py JSON of the run")
    parser.add_argument("--out", required=True)
    args = parser.parse_args()
    d = args.run_dir
    run = json.load(open(os.path.join(d, "run.json")))
    engage_ns = run["engage_ns"]

    latency = read_rows(os.path.join(d, "latency.csv"))
    e2e = [int(r["e2e_ns"]) for r in latency if int(r["source_t_ns"]) >= engage_ns]
    applied = {int(r["source_t_ns"]) for r in latency if int(r["source_t_ns"]) >= engage_ns}

    master = read_rows(os.path.join(d, "master_joint_state.csv"))
    commands = read_rows(os.path.join(d, "cartesian_command.csv"))
    slave = read_rows(os.path.join(d, "slave_joint_state.csv"))
    master_times = sorted(int(r["t_ns"]) for r in master)
    command_sources = {int(r["source_t_ns"]) for r in commands}
    lost = mapper_skipped = slave_skipped = window_samples = 0
    if applied:
        first, last = min(applied), max(applied)
        window = [t for t in master_times if first <= t <= last]
        window_samples = len(window)
        for t in window:
            if t in applied:
                continue
            lost += 1
            if t in command_sources:
                slave_skipped += 1
            else:
                mapper_skipped += 1
    window_s = (max(applied) - min(applied)) * 1e-9 if applied else 0.0

    hops = {"mapper_hop": [], "slave_hop": [], "slave_source": []}
    for r in read_rows(os.path.join(d, "status.csv")):
        if int(r["t_ns"]) < engage_ns or r["state"] != "engaged":
            continue
        if r["station"] == "mapper" and int(r["hop_latency_last_ns"]) > 0:
            hops["mapper_hop"].append(int(r["hop_latency_last_ns"]))
        elif r["station"] == "slave" and int(r["hop_latency_last_ns"]) > 0:
            hops["slave_hop"].append(int(r["hop_latency_last_ns"]))
            hops["slave_source"].append(int(r["source_latency_last_ns"]))

    procs = json.load(open(args.procs)) if args.procs else {}
    # CPU time each station spends per master sample, over the sampler's steady window.
    rate = window_samples / window_s if window_s > 0 else None
    cost = {name: round(p["cpu_pct"] / 100.0 / rate * 1e6, 1)
            for name, p in procs.items() if rate and p.get("cpu_pct") is not None}
    handled = {"master": len(master), "mapper": len(commands), "slave": len(slave)}
    result = {
        "run_dir": os.path.abspath(d),
        "result": run.get("result"),
        "exit_codes": run.get("exit_codes"),
        "e2e": summary_us(e2e),
        "applied_window_s": round(window_s, 3),
        "master_samples_in_window": window_samples,
        "achieved_master_rate_hz": round(window_samples / window_s, 1) if window_s > 0 else None,
        "lost": lost,
        "lost_detail": {
            "mapper_skipped": mapper_skipped,
            "slave_skipped": slave_skipped,
            "dds_gaps_master": seq_gaps(int(r["seq"]) for r in master),
            "dds_gaps_command": seq_gaps(int(r["seq"]) for r in commands),
            "dds_gaps_slave": seq_gaps(int(r["seq"]) for r in slave),
        },
        "status_hops_us": {k: summary_us(v) for k, v in hops.items()},
        "cpu_pct": {k: v["cpu_pct"] for k, v in procs.items()},
        "peak_rss_kb": {k: v["peak_rss_kb"] for k, v in procs.items()},
        "cpu_us_per_master_sample": cost,
        "samples": handled,
    }
    with open(args.out, "w") as f:
        json.dump(result, f, indent=2)
    e = result["e2e"]
    print(f"analyze: {d}: e2e p50 {e['p50_us']} us, p99 {e['p99_us']} us, max {e['max_us']} us, lost {lost} "
          f"of {window_samples}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
