#!/usr/bin/python3
"""Collects the run folders of run_latency.sh into bench/results/latency.json and latency.md."""
import argparse
import datetime
import json
import os
import platform
import subprocess
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.realpath(__file__))))
sys.path.insert(0, os.path.join(ROOT, "tools", "report"))
from recording_report.percentile import percentile  # noqa: E402


def load(path):
    try:
        with open(path) as f:
            return json.load(f)
    except (OSError, ValueError):
        return None


def machine():
    model = "unknown"
    try:
        out = subprocess.run(["lscpu"], capture_output=True, text=True, check=False).stdout
        for line in out.splitlines():
            if line.startswith("Model name:"):
                model = line.split(":", 1)[1].strip()
    except OSError:
        pass
    return {"cpu_model": model, "cores": os.cpu_count(), "kernel": platform.release()}


def ratio(a, b):
    return round(a / b, 2) if a is not None and b else None


def fmt(v, digits=1):
    return "—" if v is None else f"{v:.{digits}f}"


def pair(x):
    """'p50 / p99' of a latency summary, or a dash."""
    return "—" if not x else f"{fmt(x['p50_us'])} / {fmt(x['p99_us'])}"


def rate_row(out_root, rate):
    base = {}
    for key, name in (("1hop_raw", "1hop_raw"), ("2hop_raw", "2hop_raw"), ("2hop_station", "2hop_station"),
                      ("2hop_raw_system", "2hop_raw_system")):
        b = load(os.path.join(out_root, f"baseline_{rate}hz_{name}.json"))
        procs = load(os.path.join(out_root, f"baseline_{rate}hz_{name}.procs.json")) or {}
        base[key] = None if b is None else {**b["latency"], "lost": b["lost"], "sent": b["sent"],
                                            "observer_received": b.get("observer_received"),
                                            "cpu_pct": {k: v["cpu_pct"] for k, v in procs.items()
                                                        if k != "orchestrator"}}
    a = load(os.path.join(out_root, f"system_{rate}hz", "analysis.json")) or {}
    rp = load(os.path.join(out_root, f"replay_{rate}hz", "analysis.json"))
    replay = None if rp is None else {
        "e2e_p50_us": rp["e2e"]["p50_us"], "e2e_p99_us": rp["e2e"]["p99_us"], "e2e_max_us": rp["e2e"]["max_us"],
        "lost": rp["lost"], "lost_detail": rp["lost_detail"], "master_samples_in_window": rp["master_samples_in_window"],
        "cpu_pct": rp["cpu_pct"], "status_hops_us": {k: v.get("p50_us") for k, v in rp["status_hops_us"].items()},
        "result": rp.get("result")}
    e2e = a.get("e2e", {})
    raw2 = base["2hop_raw"] or {}
    shaped = base["2hop_raw_system"] or {}
    return {
        "rate_hz": float(rate),
        "e2e_p50_us": e2e.get("p50_us"),
        "e2e_p99_us": e2e.get("p99_us"),
        "e2e_max_us": e2e.get("max_us"),
        "e2e_count": e2e.get("count"),
        "baseline_p50_us": raw2.get("p50_us"),
        "baseline_p99_us": raw2.get("p99_us"),
        "baseline_max_us": raw2.get("max_us"),
        "lost": a.get("lost"),
        "lost_detail": a.get("lost_detail"),
        "master_samples_in_window": a.get("master_samples_in_window"),
        "achieved_master_rate_hz": a.get("achieved_master_rate_hz"),
        "overhead_ratio": ratio(e2e.get("p50_us"), raw2.get("p50_us")),
        "overhead_ratio_p99": ratio(e2e.get("p99_us"), raw2.get("p99_us")),
        # Against the raw chain with the system's data flow (feedback, observer): the framework's own cost.
        "system_shape_p50_us": shaped.get("p50_us"),
        "system_shape_p99_us": shaped.get("p99_us"),
        "overhead_ratio_system_shape": ratio(e2e.get("p50_us"), shaped.get("p50_us")),
        "overhead_ratio_system_shape_p99": ratio(e2e.get("p99_us"), shaped.get("p99_us")),
        "cpu_ratio_system_shape": cpu_ratios(a, procs_of(out_root, rate, "2hop_raw_system"), rate),
        "open": open_row(out_root, rate, raw2, shaped),
        "cpu_pct": a.get("cpu_pct"),
        "peak_rss_kb": a.get("peak_rss_kb"),
        "cpu_us_per_master_sample": a.get("cpu_us_per_master_sample"),
        "status_hops_us": {k: {"p50_us": v.get("p50_us"), "p99_us": v.get("p99_us"), "count": v.get("count")}
                           for k, v in a.get("status_hops_us", {}).items()},
        "baseline": base,
        "replay": replay,
        "result": a.get("result"),
        "run_dir": a.get("run_dir"),
    }


def netns_row(out_root, rate):
    """The stations and the raw 2-hop chain across the netns hosts (run_latency.sh netns_runs)."""
    a = load(os.path.join(out_root, f"netns_{rate}hz", "analysis.json")) or {}
    raw = load(os.path.join(out_root, f"netns_baseline_{rate}hz.json")) or {}
    e2e, lat = a.get("e2e", {}), raw.get("latency", {})
    return {"rate_hz": float(rate), "e2e_p50_us": e2e.get("p50_us"), "e2e_p99_us": e2e.get("p99_us"),
            "lost": a.get("lost"), "lost_detail": a.get("lost_detail"),
            "master_samples_in_window": a.get("master_samples_in_window"),
            "baseline_p50_us": lat.get("p50_us"), "baseline_p99_us": lat.get("p99_us"), "baseline_lost": raw.get("lost"),
            "baseline_sent": raw.get("sent"),
            "overhead_ratio": ratio(e2e.get("p50_us"), lat.get("p50_us")),
            "overhead_ratio_p99": ratio(e2e.get("p99_us"), lat.get("p99_us")), "result": a.get("result")}


def realtime_row(out_root, rate):
    """local_open.yaml with real-time settings against the same deployment without them."""
    rows = {}
    for key, name in (("realtime", f"realtime_{rate}hz"), ("normal", f"open_{rate}hz")):
        a = load(os.path.join(out_root, name, "analysis.json")) or {}
        e2e = a.get("e2e", {})
        rows[key] = {"e2e_p50_us": e2e.get("p50_us"), "e2e_p99_us": e2e.get("p99_us"), "e2e_max_us": e2e.get("max_us"),
                     "lost": a.get("lost"), "master_samples_in_window": a.get("master_samples_in_window"),
                     "cpu_us_per_master_sample": a.get("cpu_us_per_master_sample"), "result": a.get("result")}
    return {"rate_hz": float(rate), **rows}


# Station -> the process of the raw chain in its role (the launcher's recorder: the observer).
ROLES = {"master": "source", "mapper": "relay1", "slave": "sink", "launcher": "observer"}


def procs_of(out_root, rate, name):
    return load(os.path.join(out_root, f"baseline_{rate}hz_{name}.procs.json")) or {}


def cpu_ratios(analysis, procs, rate):
    """CPU per master sample of each station / that of the raw process in its role (same rate)."""
    per_sample = analysis.get("cpu_us_per_master_sample") or {}
    out = {}
    for station, role in ROLES.items():
        raw_pct = (procs.get(role) or {}).get("cpu_pct")
        if per_sample.get(station) is None or not raw_pct:
            continue
        # The raw chain runs at the nominal rate: its CPU share / rate is its cost per sample.
        out[station] = round(per_sample[station] / (raw_pct / 100.0 / float(rate) * 1e6), 2)
    return out


def open_row(out_root, rate, raw2, shaped):
    """The open run of the same rate (local_open.yaml, unsecured like the raw chain): like for like."""
    a = load(os.path.join(out_root, f"open_{rate}hz", "analysis.json"))
    if a is None:
        return None
    e2e = a.get("e2e", {})
    return {"e2e_p50_us": e2e.get("p50_us"), "e2e_p99_us": e2e.get("p99_us"), "lost": a.get("lost"),
            "master_samples_in_window": a.get("master_samples_in_window"),
            "ratio_p50": ratio(e2e.get("p50_us"), raw2.get("p50_us")),
            "ratio_p99": ratio(e2e.get("p99_us"), raw2.get("p99_us")),
            "ratio_system_shape_p50": ratio(e2e.get("p50_us"), shaped.get("p50_us")),
            "ratio_system_shape_p99": ratio(e2e.get("p99_us"), shaped.get("p99_us")),
            "cpu_us_per_master_sample": a.get("cpu_us_per_master_sample"),
            "cpu_ratio_chain": cpu_ratios(a, procs_of(out_root, rate, "2hop_raw"), rate),
            "cpu_ratio_system_shape": cpu_ratios(a, procs_of(out_root, rate, "2hop_raw_system"), rate)}


def growth_row(out_root, rate, n):
    d = os.path.join(out_root, f"growth_{rate}hz_{n}slaves")
    probe = load(os.path.join(d, "probe.json")) or {}
    procs = load(os.path.join(d, "procs.json")) or {}
    run = load(os.path.join(d, "run.json")) or {}
    slaves = {name: {"p50_us": s["e2e"]["p50_us"], "p99_us": s["e2e"]["p99_us"], "max_us": s["e2e"]["max_us"],
                     "applied_commands": s["applied_commands"], "samples": s["samples"],
                     "sequence_gaps": s["sequence_gaps"]}
              for name, s in sorted(probe.items())}
    p50s = [s["p50_us"] for s in slaves.values() if s["applied_commands"]]
    p99s = [s["p99_us"] for s in slaves.values() if s["applied_commands"]]
    slave_cpu = {k: v["cpu_pct"] for k, v in procs.items() if k.startswith("slave")}
    return {
        "rate_hz": float(rate),
        "slaves": n,
        "slaves_reporting": len(p50s),
        "e2e_p50_us_median": percentile(p50s, 0.5) if p50s else None,
        "e2e_p99_us_worst": max(p99s) if p99s else None,
        "per_slave": slaves,
        "cpu_pct": {k: v["cpu_pct"] for k, v in procs.items()},
        "slaves_cpu_pct_total": round(sum(v for v in slave_cpu.values() if v is not None), 1) if slave_cpu else None,
        "peak_rss_kb": {k: v["peak_rss_kb"] for k, v in procs.items()},
        "result": run.get("result"),
    }


def markdown(doc):
    m = doc["machine"]
    lines = [
        "# End-to-end latency: the system vs raw Fast DDS",
        "",
        f"Date: {doc['date']}. Machine: {m['cpu_model']}, {m['cores']} cores (kernel {m['kernel']}). "
        f"Load average before / after: {doc['load_before']} / {doc['load_after']} (the machine is shared).",
        f"Command: `{doc['command']}`. Durations: system {doc['durations_s']['system']} s of motion per rate, "
        f"baseline {doc['durations_s']['baseline']} s, growth {doc['durations_s']['growth']} s.",
        "",
        "e2e = master sample time -> slave cycle that applied the command (latency.csv). Baseline = 2-hop raw "
        "Fast DDS chain (source -> relay -> sink, listener callbacks) at the same rate with the same profiles and "
        "stream QoS. Ratio = e2e p50 / baseline p50. Lost = master samples the slave never applied, between the "
        "first and last applied. Latencies in µs.",
        "",
        "| rate [Hz] | e2e p50 | e2e p99 | e2e max | raw 1-hop p50 / p99 | raw 2-hop p50 / p99 | station-style 2-hop p50 / p99 "
        "| ratio p50 (p99) | lost / samples | CPU % master / mapper / slave / launcher | peak RSS [MB] master / mapper / slave |",
        "|---|---|---|---|---|---|---|---|---|---|---|",
    ]
    for r in doc["rates"]:
        b = r["baseline"]

        cpu = r.get("cpu_pct") or {}
        rss = r.get("peak_rss_kb") or {}
        lost = "—" if r["lost"] is None else f"{r['lost']} / {r['master_samples_in_window']}"
        rate_text = f"{r['rate_hz']:g}"
        if r.get("achieved_master_rate_hz") and abs(r["achieved_master_rate_hz"] - r["rate_hz"]) > 0.02 * r["rate_hz"]:
            rate_text += f" (achieved {r['achieved_master_rate_hz']:g})"
        lines.append(
            f"| {rate_text} | {fmt(r['e2e_p50_us'])} | {fmt(r['e2e_p99_us'])} | {fmt(r['e2e_max_us'])} | "
            f"{pair(b['1hop_raw'])} | {pair(b['2hop_raw'])} | {pair(b['2hop_station'])} | "
            f"{fmt(r['overhead_ratio'], 2)} ({fmt(r['overhead_ratio_p99'], 2)}) | {lost} | "
            + " / ".join(fmt(cpu.get(k)) for k in ("master", "mapper", "slave", "launcher")) + " | "
            + " / ".join(fmt(rss[k] / 1024.0) if rss.get(k) else "—" for k in ("master", "mapper", "slave")) + " |")
    lines += ["", "Like for like: the open runs (local_open.yaml, unsecured as the raw chain; SECURITY_RATES) "
              "against the raw 2-hop chain and against the raw chain with the system's data flow (`--shape "
              "system`: the sink's feedback read by the relay, as the mapper reads the slave's JointState, and an "
              "observer reading every topic, as the recorder does). CPU ratio = CPU µs per master sample of the "
              "station / that of the raw process in its role (source, relay, sink, observer).", "",
              "| rate [Hz] | open e2e p50 / p99 | raw 2-hop p50 / p99 | system-shaped raw p50 / p99 | ratio to raw "
              "2-hop p50 (p99) | ratio to system-shaped p50 (p99) | CPU ratio master / mapper / slave / launcher to "
              "raw 2-hop | to system-shaped |",
              "|---|---|---|---|---|---|---|---|"]
    for r in doc["rates"]:
        o = r.get("open")
        if o is None:
            continue
        b = r["baseline"]

        def ratios(x):
            return " / ".join(fmt((x or {}).get(k), 2) for k in ("master", "mapper", "slave", "launcher"))

        lines.append(f"| {r['rate_hz']:g} | {fmt(o['e2e_p50_us'])} / {fmt(o['e2e_p99_us'])} | {pair(b['2hop_raw'])} | "
                     f"{pair(b.get('2hop_raw_system'))} | {fmt(o['ratio_p50'], 2)} ({fmt(o['ratio_p99'], 2)}) | "
                     f"{fmt(o['ratio_system_shape_p50'], 2)} ({fmt(o['ratio_system_shape_p99'], 2)}) | "
                     f"{ratios(o['cpu_ratio_chain'])} | {ratios(o['cpu_ratio_system_shape'])} |")
    lines += ["", "Where the losses are (per rate): mapper_skipped = master samples the mapper never turned into a "
              "command, slave_skipped = commands the slave never applied (overwritten in its mailbox before it took them), "
              "dds_gaps_* = sequence gaps as the recorder saw them.", ""]
    lines += ["| rate [Hz] | mapper_skipped | slave_skipped | dds gaps master / command / slave | CPU µs per master "
              "sample master / mapper / slave | status hop p50 master->mapper / mapper->slave / master->slave [µs] |",
              "|---|---|---|---|---|---|"]
    for r in doc["rates"]:
        ld = r.get("lost_detail") or {}
        c = r.get("cpu_us_per_master_sample") or {}
        h = r.get("status_hops_us") or {}
        lines.append(
            f"| {r['rate_hz']:g} | {ld.get('mapper_skipped', '—')} | {ld.get('slave_skipped', '—')} | "
            f"{ld.get('dds_gaps_master', '—')} / {ld.get('dds_gaps_command', '—')} / {ld.get('dds_gaps_slave', '—')} | "
            + " / ".join(fmt(c.get(k)) for k in ("master", "mapper", "slave")) + " | "
            + " / ".join(fmt((h.get(k) or {}).get("p50_us")) for k in ("mapper_hop", "slave_hop", "slave_source"))
            + " |")
    lines += ["", "Without the master's IK: the same runs with the master station's replay driver playing back the "
              "sim run's master samples (a check: the sim driver computes its next sample after publishing the "
              "current one, so its constrained IK should not count in e2e). CPU of the raw baseline's processes "
              "for comparison.", "",
              "| rate [Hz] | replay e2e p50 / p99 / max | replay lost | replay ratio p50 | replay CPU % master / "
              "mapper / slave | raw 2-hop CPU % source / relay / sink | station-style 2-hop CPU % source / relay / sink |",
              "|---|---|---|---|---|---|---|"]
    for r in doc["rates"]:
        rp = r.get("replay")
        b = r["baseline"]

        def cpus(x):
            c = (x or {}).get("cpu_pct") or {}
            return " / ".join(fmt(c.get(k)) for k in ("source", "relay1", "sink"))

        if rp is None:
            lines.append(f"| {r['rate_hz']:g} | — | — | — | — | {cpus(b['2hop_raw'])} | {cpus(b['2hop_station'])} |")
            continue
        c = rp.get("cpu_pct") or {}
        lines.append(
            f"| {r['rate_hz']:g} | {fmt(rp['e2e_p50_us'])} / {fmt(rp['e2e_p99_us'])} / {fmt(rp['e2e_max_us'])} | "
            f"{rp['lost']} / {rp['master_samples_in_window']} | {fmt(ratio(rp['e2e_p50_us'], r['baseline_p50_us']), 2)} | "
            + " / ".join(fmt(c.get(k)) for k in ("master", "mapper", "slave"))
            + f" | {cpus(b['2hop_raw'])} | {cpus(b['2hop_station'])} |")
    lines += ["", "## Across the netns hosts", "",
              "The stations on the netns test bed (deploy/netns/run.sh --open: master station and mapper on the "
              "master host, slave station on the slave host, teleop-launch on the console host, UDPv4 over veths "
              "and a bridge) against the raw 2-hop chain across the same namespaces (netns_baseline.py: source "
              "and relay on the master host, sink on the slave host). Both unsecured."]
    if doc.get("netns_skipped"):
        lines += ["", f"Skipped: {doc['netns_skipped']}"]
    lines += ["", "| rate [Hz] | e2e p50 / p99 | raw 2-hop p50 / p99 | ratio p50 (p99) | lost / samples | raw lost / sent |",
              "|---|---|---|---|---|---|"]
    for r in doc.get("netns", []):
        lost = "—" if r["lost"] is None else f"{r['lost']} / {r['master_samples_in_window']}"
        raw_lost = "—" if r["baseline_lost"] is None else f"{r['baseline_lost']} / {r['baseline_sent']}"
        lines.append(f"| {r['rate_hz']:g} | {fmt(r['e2e_p50_us'])} / {fmt(r['e2e_p99_us'])} | "
                     f"{fmt(r['baseline_p50_us'])} / {fmt(r['baseline_p99_us'])} | {fmt(r['overhead_ratio'], 2)} "
                     f"({fmt(r['overhead_ratio_p99'], 2)}) | {lost} | {raw_lost} |")
    lines += ["", "## Real-time settings", "",
              "local_open.yaml with `realtime: {priority: 50, lock_memory: true}` on every station (SCHED_FIFO, "
              "mlockall; docs/deployment.md) against the open run of the same rate (no real-time settings). The "
              "launcher (recorder) runs at normal priority in both.", "",
              "| rate [Hz] | settings | e2e p50 / p99 / max | lost / samples | CPU µs per master sample master / mapper / slave |",
              "|---|---|---|---|---|"]
    for r in doc.get("realtime", []):
        for key, label in (("normal", "none"), ("realtime", "SCHED_FIFO 50 + mlockall")):
            x = r[key]
            c = x.get("cpu_us_per_master_sample") or {}
            lost = "—" if x["lost"] is None else f"{x['lost']} / {x['master_samples_in_window']}"
            lines.append(f"| {r['rate_hz']:g} | {label} | {fmt(x['e2e_p50_us'])} / {fmt(x['e2e_p99_us'])} / "
                         f"{fmt(x['e2e_max_us'])} | {lost} | "
                         + " / ".join(fmt(c.get(k)) for k in ("master", "mapper", "slave")) + " |")
    lines += ["", "## Growth: slave stations following one master", "",
              "Extra `teleop-slave --name slaveK` processes next to the launcher's run; each slave's latency from its "
              "own JointState (station_id) by teleop_slave_latency_probe. A slave that applied far fewer commands "
              "than the master sent was starved of CPU (or armed late and refused to jump). Deployment: "
              f"{doc.get('growth_deployment') or 'the base deployment'}.", "",
              "| rate [Hz] | slaves | e2e p50 (median of slaves) | e2e p99 (worst slave) | CPU % of all slaves | "
              "CPU % master / mapper | per-slave p50 [µs] (commands applied) |",
              "|---|---|---|---|---|---|---|"]
    for g in doc["growth"]:
        cpu = g.get("cpu_pct") or {}
        per = ", ".join(f"{k} {fmt(v['p50_us'])} ({v['applied_commands']})" for k, v in g["per_slave"].items())
        lines.append(
            f"| {g['rate_hz']:g} | {g['slaves']} ({g['slaves_reporting']} reporting) | {fmt(g['e2e_p50_us_median'])} | "
            f"{fmt(g['e2e_p99_us_worst'])} | {fmt(g['slaves_cpu_pct_total'])} | {fmt(cpu.get('master'))} / "
            f"{fmt(cpu.get('mapper'))} | {per} |")
    lines.append("")
    return "\n".join(lines)


def main():
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--out-root", required=True)
    parser.add_argument("--rates", required=True)
    parser.add_argument("--growth-rates", required=True)
    parser.add_argument("--growth-counts", required=True)
    parser.add_argument("--netns-rates", default="")
    parser.add_argument("--growth-deployment", default="")
    parser.add_argument("--realtime-rates", default="")
    parser.add_argument("--load-before", default="?")
    parser.add_argument("--load-after", default="?")
    parser.add_argument("--command", default="bench/latency/run_latency.sh")
    parser.add_argument("--out-json", required=True)
    parser.add_argument("--out-md", required=True)
    args = parser.parse_args()
    quick = "--quick" in args.command
    doc = {
        "date": datetime.datetime.now(datetime.timezone.utc).replace(microsecond=0).isoformat(),
        "machine": machine(),
        "command": args.command,
        "quick": quick,
        "durations_s": {"system": 8 if quick else 60, "baseline": 4 if quick else 20, "growth": 5 if quick else 20},
        "load_before": args.load_before,
        "load_after": args.load_after,
        "out_root": os.path.abspath(args.out_root),
        "growth_deployment": os.path.relpath(args.growth_deployment, ROOT) if args.growth_deployment else None,
        "rates": [rate_row(args.out_root, r) for r in args.rates.split()],
        "growth": [growth_row(args.out_root, r, int(n)) for r in args.growth_rates.split()
                   for n in args.growth_counts.split()],
        "netns": [netns_row(args.out_root, r) for r in args.netns_rates.split()],
        "realtime": [realtime_row(args.out_root, r) for r in args.realtime_rates.split()],
    }
    skipped = os.path.join(args.out_root, "netns_skipped.txt")
    if os.path.exists(skipped):
        with open(skipped) as f:
            doc["netns_skipped"] = f.read().strip()
        doc["netns"] = []
    with open(args.out_json, "w") as f:
        json.dump(doc, f, indent=2)
        f.write("\n")
    with open(args.out_md, "w") as f:
        f.write(markdown(doc))
    print(markdown(doc))
    return 0


if __name__ == "__main__":
    sys.exit(main())
