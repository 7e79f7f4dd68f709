#!/usr/bin/python3
"""Writes the deployment and scenario files of one latency run into its run folder.

The deployment is built on the base deployment (config/deployments/local.yaml by default; `base:`
with its absolute path) and changes the DDS domain, the protection, and master_station.rate_hz =
slave_station.rate_hz = the run's rate (and the slave's max_cycle_rate_hz at least twice it). The scenario is a +X/-X line under no constraint whose time step is 1 / rate (the
sim master driver steps its trajectory by time_step_s, independent of rate_hz, so both must
change together), back and forth in 10 s legs so a long run stays in the workspace.
"""
import argparse
import csv
import json
import os
import re
import sys

import yaml

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "deploy"))
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "tools", "report"))
import deployment_file  # noqa: E402  (deploy/deployment_file.py: files built on a base)
from recording_report.parameters import declared_bound  # noqa: E402  (config/parameters.json)

# The highest max_cycle_rate_hz a deployment may set (config/parameters.json, teleop-params --json).
MAX_CYCLE_RATE_BOUND_HZ = declared_bound("deployment", "slave_station", "max_cycle_rate_hz", "max")


def main():
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--base-deployment", required=True)
    parser.add_argument("--rate-hz", type=float, required=True)
    parser.add_argument("--duration-s", type=float, required=True, help="motion time of the scenario")
    parser.add_argument("--speed-m-s", type=float, default=0.01)
    parser.add_argument("--leg-s", type=float, default=10.0, help="length of one +X or -X leg")
    parser.add_argument("--domain-id", type=int, required=True)
    parser.add_argument("--out-dir", required=True)
    parser.add_argument("--protection", choices=["encrypt", "sign"],
                        help="DDS Security protection of the streams (a secured base deployment only)")
    parser.add_argument("--replay-run", help="run folder of a sim run: replay its master samples from the engage on "
                                             "(driver replay: no master IK in the loop)")
    args = parser.parse_args()
    os.makedirs(args.out_dir, exist_ok=True)

    base = os.path.abspath(args.base_deployment)
    deployment = {"base": base, "description": f"latency benchmark at {args.rate_hz:g} Hz (from {base})",
                  "transport": {"domain_id": args.domain_id}, "master_station": {}, "slave_station": {}}
    if args.protection:
        security = deployment_file.load(base)["transport"].get("security")
        if not isinstance(security, dict):
            parser.error(f"--protection needs a secured base deployment; {base} has security: {security!r}")
        deployment["transport"]["security"] = {"protection": args.protection}
    deployment["master_station"]["rate_hz"] = args.rate_hz
    deployment["master_station"]["driver"] = "sim"
    if args.replay_run:
        with open(os.path.join(args.replay_run, "run.json")) as f:
            engage_ns = json.load(f)["engage_ns"]
        replay = os.path.abspath(os.path.join(args.out_dir, "replay_master.csv"))
        # The replay driver reads t_ns,seq,q1..qN exactly: keep those columns (by name) of the
        # recording, which has more (writer, arrival_mono_ns; docs/recordings.md).
        with open(os.path.join(args.replay_run, "master_joint_state.csv"), newline="") as f, \
                open(replay, "w", newline="") as out:
            reader = csv.DictReader(f)
            columns = ["t_ns", "seq"] + sorted((c for c in reader.fieldnames if re.fullmatch(r"q\d+", c)),
                                               key=lambda c: int(c[1:]))
            out.write(",".join(columns) + "\n")
            for row in reader:
                if int(row["t_ns"]) >= engage_ns:
                    out.write(",".join(row[c] for c in columns) + "\n")
        deployment["master_station"]["driver"] = "replay"
        deployment["master_station"]["replay_file"] = replay
    deployment["slave_station"]["rate_hz"] = args.rate_hz
    # The slave's rate ceiling must be at least the rate, and above it by a margin: a ceiling at
    # the rate itself coalesces every command that jitter brings in early (they would count as
    # lost). Twice the rate, or the base's ceiling if the base file sets a higher one (a base
    # that sets none gets twice the rate, not the key's declared default: the runs are measured
    # at twice the rate, docs/benchmarks_latency.md), within the key's declared bound.
    # The cycles on the DDS reception threads (off by default): docs/benchmarks_latency.md.
    deployment["mapper"] = {"cycle_on_reception": True}
    deployment["slave_station"]["cycle_on_reception"] = True
    base_ceiling, _ = deployment_file.lookup(base, ("slave_station", "max_cycle_rate_hz"))
    deployment["slave_station"]["max_cycle_rate_hz"] = min(MAX_CYCLE_RATE_BOUND_HZ,
                                                           max(float(base_ceiling or 0.0), 2.0 * args.rate_hz))

    legs = []
    remaining, sign = args.duration_s, 1.0
    while remaining > 1e-9:
        leg = min(args.leg_s, remaining)
        legs.append({"velocity_m_s": [sign * args.speed_m_s, 0.0, 0.0], "duration_s": round(leg, 6)})
        remaining -= leg
        sign = -sign
    scenario = {
        "name": f"latency_{args.rate_hz:g}hz",
        "description": f"latency benchmark: +X/-X at {args.speed_m_s * 100:g} cm/s, {args.duration_s:g} s, "
                       f"time step 1/{args.rate_hz:g} s, no constraint",
        "seed_reference": "none (benchmark)",
        "time_step_s": 1.0 / args.rate_hz,
        "start_delay_s": 0.5,
        "settle_s": 0.5,
        "trajectory": legs,
        "constraint": "none",
    }
    # Not deployment.yaml / scenario.yaml: teleop-launch copies its inputs to those names.
    with open(os.path.join(args.out_dir, "bench_deployment.yaml"), "w") as f:
        yaml.safe_dump(deployment, f, sort_keys=False)
    with open(os.path.join(args.out_dir, "bench_scenario.yaml"), "w") as f:
        yaml.safe_dump(scenario, f, sort_keys=False)
    return 0


if __name__ == "__main__":
    sys.exit(main())
