#!/usr/bin/python3
"""The e2e latency and CPU of one transport, without restarts (docs/restart_recovery.md): one
teleop-launch run of --duration-s at --rate-hz on the deployment (optionally another participant
profile or profiles file, as restart_cycles.py), e2e from latency.csv (master sample -> the slave
cycle that applied its command; rows of master samples at or after the engage), CPU of each
process from bench/latency/proc_sampler.py (start-up excluded). Writes DIR/latency.json.

Usage: transport_latency.py --domain-id N --bin-dir DIR --out DIR [--rate-hz 100] [--duration-s 60]
                            [--deployment F] [--participant-profile P] [--profiles-file F] [--label L]
"""
import argparse
import csv
import json
import os
import signal
import subprocess
import sys

HERE = os.path.dirname(os.path.realpath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))
sys.path.insert(0, HERE)
sys.path.insert(0, os.path.join(ROOT, "tools", "report"))
sys.path.insert(0, os.path.join(ROOT, "tools", "teleop_launch"))
import restart_cycles  # noqa: E402
import process_stop  # noqa: E402
from recording_report.percentile import percentile  # noqa: E402


def stats_us(values_ns):
    if not values_ns:
        return {"count": 0}
    return {"count": len(values_ns), "p50_us": percentile(values_ns, 0.5) / 1e3, "p90_us": percentile(values_ns, 0.9) / 1e3,
            "p99_us": percentile(values_ns, 0.99) / 1e3, "max_us": max(values_ns) / 1e3}


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--domain-id", type=int, required=True)
    parser.add_argument("--bin-dir", required=True)
    parser.add_argument("--out", required=True)
    parser.add_argument("--rate-hz", type=float, default=restart_cycles.DEFAULT_RATE_HZ)
    parser.add_argument("--duration-s", type=float, default=60.0)
    parser.add_argument("--deployment", default=os.path.join(ROOT, "config", "deployments", "local.yaml"))
    parser.add_argument("--participant-profile")
    parser.add_argument("--profiles-file")
    parser.add_argument("--label", default="")
    args = parser.parse_args()
    os.makedirs(args.out, exist_ok=True)
    scenario = os.path.join(args.out, "bench_scenario.yaml")
    deployment = os.path.join(args.out, "bench_deployment.yaml")
    restart_cycles.write_scenario(scenario, args.duration_s, args.rate_hz)
    restart_cycles.write_deployment(deployment, args.deployment, args)
    procs_json = os.path.join(args.out, "procs.json")
    sampler = subprocess.Popen(["/usr/bin/python3", os.path.join(ROOT, "bench", "latency", "proc_sampler.py"),
                                "--domain-id", str(args.domain_id), "--out", procs_json])
    cmd = [os.path.join(os.path.abspath(args.bin_dir), "teleop-launch"), "--scenario", scenario, "--config", deployment,
           "--out", args.out, "--domain-id", str(args.domain_id)]
    code = 1
    try:
        with open(os.path.join(args.out, "launch.stdout"), "w") as out, \
                open(os.path.join(args.out, "launch.stderr"), "w") as err:
            launcher = subprocess.Popen(cmd, stdout=out, stderr=err)
            try:
                code = launcher.wait(timeout=args.duration_s + 120)
            except subprocess.TimeoutExpired:
                process_stop.stop_process(launcher.pid, 10.0, signal.SIGINT, launcher)
    finally:
        process_stop.stop_process(sampler.pid, 10.0, signal.SIGTERM, sampler)
    with open(os.path.join(args.out, "run.json")) as f:
        run = json.load(f)
    with open(os.path.join(args.out, "latency.csv"), newline="") as f:
        e2e = [int(r["e2e_ns"]) for r in csv.DictReader(f) if int(r["source_t_ns"]) >= run["engage_ns"]]
    try:
        with open(procs_json) as f:
            procs = json.load(f)
    except (OSError, ValueError):
        procs = {}
    result = {"label": args.label, "rate_hz": args.rate_hz, "duration_s": args.duration_s,
              "deployment": os.path.abspath(args.deployment), "participant_profile": args.participant_profile,
              "profiles_file": args.profiles_file, "launcher_exit": code, "e2e": stats_us(e2e), "cpu": procs}
    with open(os.path.join(args.out, "latency.json"), "w") as f:
        json.dump(result, f, indent=1)
    e = result["e2e"]
    print(f"transport_latency: {args.label} {args.rate_hz:g} Hz: e2e p50 {e.get('p50_us', float('nan')):.0f} us, "
          f"p99 {e.get('p99_us', float('nan')):.0f} us ({e['count']} samples); launcher exit {code}")
    return 0 if code == 0 and e["count"] > 0 else 1


if __name__ == "__main__":
    sys.exit(main())
