#!/usr/bin/python3
"""restart.json and restart.md from the run folders of bench/restart/run.sh: per transport and
station, the distribution of the restart times of restart_cycles.py (heard, hears, recovered,
loop: count, min, p50, p90, p99, max, how many within the target, how many never within the
cycle), the shared-memory evidence (restarts that listened on the killed process's port numbers,
restarts with writers still mapping a removed segment of the new ports), and the e2e latency and
CPU of each transport (transport_latency.py).

Usage: summarize.py --out-root DIR --json OUT.json --md OUT.md [--target-s 2] [--command TEXT]
                    [--machine TEXT] [--load-before TEXT] [--load-after TEXT] [--started TEXT]
Exit 0 when written.
"""
import argparse
import glob
import json
import os
import sys

HERE = os.path.dirname(os.path.realpath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))
sys.path.insert(0, os.path.join(ROOT, "tools", "report"))
from recording_report.percentile import percentile  # noqa: E402

MEASURES = ("heard_s", "hears_s", "recovered_s", "loop_s")
STATION_ORDER = {"master": 0, "mapper": 1, "slave": 2}
# A gap this long in a stream of a station that stays up counts as a disturbance (10 periods at 100 Hz).
DISTURBED_GAP_S = 0.1
# The processes whose CPU share transport_latency.py measures, in the tables' order.
CPU_PROCESSES = ("master", "mapper", "slave", "launcher")


def distribution(values, target_s):
    """Statistics of the measured values; None entries are restarts never seen within their cycle."""
    seen = sorted(v for v in values if v is not None)
    result = {"cycles": len(values), "missing": len(values) - len(seen),
              "within_target": sum(1 for v in seen if v <= target_s)}
    if seen:
        result.update({"min_s": seen[0], "p50_s": percentile(seen, 0.5), "p90_s": percentile(seen, 0.9),
                       "p99_s": percentile(seen, 0.99), "max_s": seen[-1]})
    result["all_within_target"] = result["within_target"] == len(values) and len(values) > 0
    return result


def restart_rows(out_root, target_s):
    rows = []
    for path in sorted(glob.glob(os.path.join(out_root, "restart_*", "cycles.json"))):
        with open(path) as f:
            run = json.load(f)
        cycles = run["cycles"]
        bench = run["bench"]
        row = {"transport": bench.get("label", "").split("/")[0] or "?", "station": run["station"],
               "run_dir": os.path.dirname(path), "launcher_result": run.get("result"), "bench": bench,
               "cycles": len(cycles)}
        for m in MEASURES:
            row[m] = distribution([c[m] for c in cycles], target_s)
        row["port_reused"] = sum(1 for c in cycles if c["port_reused"])
        row["stale_writers"] = sum(1 for c in cycles if c["stale_writers"])
        row["stale_and_slow"] = sum(1 for c in cycles if c["stale_writers"] and (c["recovered_s"] is None or c["recovered_s"] > target_s))
        gaps = [max(c["others_max_gap_s"].values()) for c in cycles if c.get("others_max_gap_s")]
        row["others_max_gap_s"] = max(gaps) if gaps else None
        row["others_disturbed"] = sum(1 for g in gaps if g > DISTURBED_GAP_S)
        row["mapper_master_timeouts"] = run.get("station_totals", {}).get("mapper", {}).get("master_timeouts")
        row["udp_drops"] = sum(c.get("udp_drops", 0) for c in cycles)
        ports = [p for c in cycles for p in c["new_ports"]]
        row["highest_new_port"] = max(ports) if ports else None
        row["per_cycle_recovered_s"] = [c["recovered_s"] for c in cycles]
        rows.append(row)
    rows.sort(key=lambda r: (r["transport"], STATION_ORDER.get(r["station"], 9)))
    return rows


def latency_rows(out_root):
    rows = []
    for path in sorted(glob.glob(os.path.join(out_root, "latency_*", "latency.json"))):
        with open(path) as f:
            run = json.load(f)
        cpu = {}
        for name, p in run.get("cpu", {}).items():
            if isinstance(p, dict) and "cpu_pct" in p:
                cpu[name] = p["cpu_pct"]
        rows.append({"transport": run["label"], "rate_hz": run["rate_hz"], "duration_s": run["duration_s"],
                     "run": os.path.basename(os.path.dirname(path)),
                     "e2e": run["e2e"], "cpu_pct": cpu, "launcher_exit": run["launcher_exit"]})
    rows.sort(key=lambda r: (r["rate_hz"], r["transport"], r["run"]))
    return rows


def latency_medians(rows):
    """Per transport and rate, the median over its repeats of e2e p50 and p99 and of each CPU share."""
    groups = {}
    for r in rows:
        groups.setdefault((r["rate_hz"], r["transport"]), []).append(r)
    medians = []
    for (rate, transport), runs in sorted(groups.items()):
        def med(values):
            values = sorted(v for v in values if v is not None)
            return percentile(values, 0.5) if values else None
        medians.append({"rate_hz": rate, "transport": transport, "repeats": len(runs),
                        "p50_us": med([r["e2e"].get("p50_us") for r in runs]),
                        "p99_us": med([r["e2e"].get("p99_us") for r in runs]),
                        "cpu_pct": {s: med([r["cpu_pct"].get(s) for r in runs]) for s in CPU_PROCESSES}})
    return medians


def fmt(v, digits=2):
    return "-" if v is None else f"{v:.{digits}f}"


def cpu_cell(cpu_pct):
    """A table cell of the CPU shares: master / mapper / slave / launcher."""
    return " / ".join(fmt(cpu_pct.get(s), 1) for s in CPU_PROCESSES)


def markdown(doc):
    t = doc["target_s"]
    lines = [f"# Restart recovery (bench/restart/run.sh, {doc.get('started') or 'date not given'})", ""]
    if doc.get("command"):
        lines += [f"Command: `{doc['command']}`", ""]
    if doc.get("machine"):
        lines += [f"Machine: {doc['machine']}", ""]
    if doc.get("load_before") or doc.get("load_after"):
        lines += [f"Load (uptime) before: {doc.get('load_before') or '-'}; after: {doc.get('load_after') or '-'}", ""]
    lines += [f"Each row: one teleop-launch run, the station killed with SIGKILL and started again "
              f"{doc['restart'][0]['cycles'] if doc['restart'] else 0} times "
              f"(gap and period in restart_cycles.py's bench_run.json). Seconds after the restart; "
              f"`missing`: not seen before the next kill. Target: every restart recovered within {t:g} s.",
              "",
              "| transport | station | recovered p50 / p90 / p99 / max [s] | within target | missing | heard max [s] | hears max [s] | loop p50 / max [s] | same port as the killed process | stale writers | others disturbed (longest gap [s]) |",
              "|---|---|---|---|---|---|---|---|---|---|---|"]
    for r in doc["restart"]:
        rec, lp = r["recovered_s"], r["loop_s"]
        lines.append(f"| {r['transport']} | {r['station']} | {fmt(rec.get('p50_s'))} / {fmt(rec.get('p90_s'))} / "
                     f"{fmt(rec.get('p99_s'))} / {fmt(rec.get('max_s'))} | {rec['within_target']} of {rec['cycles']} | "
                     f"{rec['missing']} | {fmt(r['heard_s'].get('max_s'))} | {fmt(r['hears_s'].get('max_s'))} | "
                     f"{fmt(lp.get('p50_s'))} / {fmt(lp.get('max_s'))} (missing {lp['missing']}) | "
                     f"{r['port_reused']} | {r['stale_writers']} | {r['others_disturbed']} ({fmt(r['others_max_gap_s'])}) |")
    lines += ["", "Columns: `heard` = first sample of the new process at the recorder; `hears` = first sign the new "
              "process receives its input (mapper: a command from a master sample after the restart; slave: a "
              "counted command in its Status; master: 'engaged' after the operator's ENGAGE, sent "
              f"{doc['restart'][0]['bench']['engage_after_s'] if doc['restart'] else '-'} s after the restart); "
              "`recovered` = max of the two; `loop` = the slave applies a command made from a master sample taken "
              "after the restart (master and slave restarts wait for the ENGAGE). `same port`: restarts that "
              "listened on the killed process's shared-memory port numbers; `stale writers`: restarts where a live "
              "process still mapped a removed segment of one of the new process's port numbers 0.5 s after the "
              "restart. `others disturbed`: cycles in which a stream of a station that stayed up (master restart: the "
              "slave's JointState; mapper: the master's and the slave's; slave: the master's and the mapper's "
              f"commands) had a gap longer than {DISTURBED_GAP_S:g} s at the recorder, from the kill to the next kill.", ""]
    if doc["latency"]:
        lines += ["## Latency and CPU of each transport (no restarts)", "",
                  "Median over the repeats (the runs alternate between the transports):", "",
                  "| transport | rate [Hz] | repeats | e2e p50 / p99 [µs] | CPU % master / mapper / slave / launcher |",
                  "|---|---|---|---|---|"]
        for m in doc["latency_medians"]:
            lines.append(f"| {m['transport']} | {m['rate_hz']:g} | {m['repeats']} | {fmt(m['p50_us'], 0)} / "
                         f"{fmt(m['p99_us'], 0)} | {cpu_cell(m['cpu_pct'])} |")
        lines += ["", "Every run:", "",
                  "| transport | rate [Hz] | run | e2e p50 / p90 / p99 / max [µs] | samples | CPU % master / mapper / slave / launcher |",
                  "|---|---|---|---|---|---|"]
        for r in doc["latency"]:
            e = r["e2e"]
            lines.append(f"| {r['transport']} | {r['rate_hz']:g} | {r['run']} | {fmt(e.get('p50_us'), 0)} / {fmt(e.get('p90_us'), 0)} / "
                         f"{fmt(e.get('p99_us'), 0)} / {fmt(e.get('max_us'), 0)} | {e['count']} | "
                         f"{cpu_cell(r['cpu_pct'])} |")
        lines.append("")
    lines += ["## Recovered time of every cycle [s]", ""]
    for r in doc["restart"]:
        lines.append(f"- {r['transport']} / {r['station']}: " +
                     " ".join("never" if v is None else f"{v:.2f}" for v in r["per_cycle_recovered_s"]))
    return "\n".join(lines) + "\n"


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--out-root", required=True)
    parser.add_argument("--json", required=True)
    parser.add_argument("--md", required=True)
    parser.add_argument("--target-s", type=float, default=2.0)
    parser.add_argument("--command", default="")
    parser.add_argument("--machine", default="")
    parser.add_argument("--load-before", default="")
    parser.add_argument("--load-after", default="")
    parser.add_argument("--started", default="")
    args = parser.parse_args()
    doc = {"target_s": args.target_s, "command": args.command, "machine": args.machine, "started": args.started,
           "load_before": args.load_before, "load_after": args.load_after,
           "restart": restart_rows(args.out_root, args.target_s), "latency": latency_rows(args.out_root)}
    doc["latency_medians"] = latency_medians(doc["latency"])
    for r in doc["restart"]:
        r["run_dir"] = os.path.relpath(r["run_dir"], args.out_root)
    with open(args.json, "w") as f:
        json.dump(doc, f, indent=1)
    with open(args.md, "w") as f:
        f.write(markdown(doc))
    return 0


if __name__ == "__main__":
    sys.exit(main())
