#!/usr/bin/python3
"""The wall benchmark over the real stations (docs/bilateral.md, "Measured: the stations"):
teleop-launch runs master station, mapper and slave station as separate processes with force
feedback on (config/deployments/local_force_feedback.yaml) and the contact scenario
(config/scenarios/contact_wall_plus_x.yaml), at each round-trip delay with the passivity
controllers off and on. The delay is the project's own injection (transport.impairment.delay_ms,
docs/impairment.md): every datagram each process sends is held RTT/4, so the four hops of the
loop (master -> mapper -> slave -> mapper -> master) add up to the round trip.

  bench/bilateral/stations_wall.py --out DIR [--delays-ms 0 20 100 200] [--passivity both|on|off]
                                   [--drift-gain G] [--wall-stiffness K] [--json FILE] [--markdown FILE]

Per run it reports the deepest penetration of the slave's EE into the wall, the largest force
at the operator's hand, the slave's swing over the last second (a sustained oscillation keeps
swinging), the operator's and the slave's force at the end, the force tracking error (the force
the operator got against the slave's, mapped to the master, from the first contact on), the
channel energies each station booked, and a verdict.
Progress goes to stderr, one line per run.
"""
import argparse
import csv
import os
import re
import subprocess
import sys
import time

import yaml

from bench_output import ROOT, add_run_arguments, write_results

# The scenario's wall, slave base frame [m]: its point's x (the wall faces -x).
with open(os.path.join(ROOT, "config/scenarios/contact_wall_plus_x.yaml")) as _f:
    WALL_X = float(yaml.safe_load(_f)["contact"][0]["point_m"][0])
ENERGY = re.compile(r"channel energy in ([0-9.]+) J / out ([0-9.]+) J")
SWING_LIMIT_M = 0.002  # more swing than this in the last second: still oscillating

# The results table: (header, cell of a result).
COLUMNS = (
    ("round trip [ms]", "{round_trip_ms:g}"),
    ("passivity", lambda r: "on" if r["passivity"] else "off"),
    ("deepest penetration [mm]", "{deepest_penetration_mm:.2f}"),
    ("largest operator force [N]", "{largest_operator_force_n:.2f}"),
    ("slave swing in the last 1 s [mm]", "{slave_swing_last_1s_mm:.2f}"),
    ("operator force at the end [N]", "{operator_force_at_end_n:.2f}"),
    ("slave contact force at the end [N]", "{slave_contact_force_at_end_n:.1f}"),
    ("force tracking RMS [N]", "{force_tracking_rms_n:.2f}"),
    ("hand ahead of the device at the end [mm]", "{hand_ahead_of_device_at_end_mm:.1f}"),
    ("energy master in / out [J]", "{master_energy_in_j:.3f} / {master_energy_out_j:.3f}"),
    ("energy slave in / out [J]", "{slave_energy_in_j:.3f} / {slave_energy_out_j:.3f}"),
    ("slave holds", "{slave_holds}"),
    ("verdict", "{verdict}"),
)


def deployment_text(delay_ms, passivity, max_age_s, drift_gain):
    return (f"# written by bench/bilateral/stations_wall.py\n"
            f"base: {os.path.join(ROOT, 'config/deployments/local_force_feedback.yaml')}\n"
            f"description: wall benchmark, round trip {delay_ms} ms, passivity {passivity}\n"
            f"transport:\n  impairment:\n    enabled: {'true' if delay_ms > 0 else 'false'}\n"
            f"    delay_ms: {delay_ms / 4.0}\n"
            f"force_feedback:\n  passivity: {'true' if passivity else 'false'}\n  max_age_s: {max_age_s}\n"
            + (f"  passivity_drift_gain_1_s: {drift_gain}\n" if drift_gain is not None else ""))


def rows(path):
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def energy(log_path):
    with open(log_path, errors="replace") as f:
        found = ENERGY.findall(f.read())
    return tuple(float(v) for v in found[-1]) if found else (float("nan"), float("nan"))


def judge(run_dir):
    master = sorted(rows(os.path.join(run_dir, "master_desired.csv")), key=lambda r: int(r["t_ns"]))
    slave = sorted(rows(os.path.join(run_dir, "slave_ee.csv")), key=lambda r: int(r["t_ns"]))
    force = [(float(r["displayed_fx"]) ** 2 + float(r["displayed_fy"]) ** 2 + float(r["displayed_fz"]) ** 2) ** 0.5
             for r in master]
    x = [float(r["x"]) for r in slave]
    t_end = int(slave[-1]["t_ns"])
    last_s = [float(r["x"]) for r in slave if int(r["t_ns"]) > t_end - 1_000_000_000]
    end_rows = [r for r in master if int(r["t_ns"]) > int(master[-1]["t_ns"]) - 300_000_000]
    master_in, master_out = energy(os.path.join(run_dir, "master.log"))
    slave_in, slave_out = energy(os.path.join(run_dir, "slave.log"))
    with open(os.path.join(run_dir, "slave.log"), errors="replace") as f:
        holds = len(re.findall(r"-> holding", f.read()))
    # The mapper's force (f_master = force_scale R^T f_slave, stamped with the slave's measurement
    # time) is what the operator should feel; from the first contact on, each master cycle's
    # displayed force against the newest such force measured before it: the force tracking error.
    mapped = sorted(((int(r["measured_t_ns"]), float(r["fx"]), float(r["fy"]), float(r["fz"]))
                     for r in rows(os.path.join(run_dir, "master_force.csv"))))
    wrench = rows(os.path.join(run_dir, "slave_wrench.csv"))
    contact = next((m[0] for m in mapped if (m[1] ** 2 + m[2] ** 2 + m[3] ** 2) ** 0.5 > 0.1), None)
    errors, i = [], 0
    for r in master:
        t = int(r["t_ns"])
        while i + 1 < len(mapped) and mapped[i + 1][0] <= t:
            i += 1
        if contact is None or t < contact or not mapped or mapped[i][0] > t:
            continue
        errors.append(sum((float(r[f"displayed_f{a}"]) - mapped[i][k + 1]) ** 2 for k, a in enumerate("xyz")))
    tracking_rms = (sum(errors) / len(errors)) ** 0.5 if errors else float("nan")
    wrench_end = [r for r in wrench if int(r["t_ns"]) > int(wrench[-1]["t_ns"]) - 300_000_000] if wrench else []
    slave_force_end = (sum((float(r["fx"]) ** 2 + float(r["fy"]) ** 2 + float(r["fz"]) ** 2) ** 0.5
                           for r in wrench_end) / max(1, len(wrench_end)))
    swing = max(last_s) - min(last_s)
    end_force = sum(abs(float(r["displayed_fx"])) for r in end_rows) / max(1, len(end_rows))
    end_gap = sum(float(r["path_x"]) - float(r["desired_x"]) for r in end_rows) / max(1, len(end_rows))
    on_wall = last_s and min(last_s) > WALL_X - 0.0005
    verdict = ("sustained oscillation" if swing > SWING_LIMIT_M
               else "settled on the wall" if on_wall else "settled, wall lost (drift)")
    return {
        "deepest_penetration_mm": 1000.0 * max(0.0, max(x) - WALL_X),
        "largest_operator_force_n": max(force),
        "slave_swing_last_1s_mm": 1000.0 * swing,
        "operator_force_at_end_n": end_force,
        "slave_contact_force_at_end_n": slave_force_end,
        "force_tracking_rms_n": tracking_rms,
        "hand_ahead_of_device_at_end_mm": 1000.0 * end_gap,
        "master_energy_in_j": master_in, "master_energy_out_j": master_out,
        "slave_energy_in_j": slave_in, "slave_energy_out_j": slave_out,
        "slave_holds": holds,
        "verdict": verdict,
    }


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0],
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    add_run_arguments(parser)
    parser.add_argument("--delays-ms", type=float, nargs="+", default=[0, 20, 100, 200],
                        help="round-trip delays [ms] (default: 0 20 100 200)")
    parser.add_argument("--max-age-s", type=float, default=0.25,
                        help="force_feedback.max_age_s of the runs: the force must be younger than the "
                             "round trip's slave-to-master half (default 0.25; the deployment's 0.05 refuses "
                             "a force delayed by 100 ms)")
    parser.add_argument("--drift-gain", type=float,
                        help="force_feedback.passivity_drift_gain_1_s of the runs (default: the deployment's)")
    parser.add_argument("--settle-s", type=float, default=5.0,
                        help="how long the hand keeps pushing after its path stops (the scenario's settle_s; "
                             "default 5: a contact that settles slowly is judged settled)")
    parser.add_argument("--wall-stiffness", type=float,
                        help="the wall's stiffness_n_m (default: the scenario's, 20 000 N/m)")
    parser.add_argument("--passivity", choices=("both", "on", "off"), default="both",
                        help="runs with the passivity controllers on, off or both (default both)")
    args = parser.parse_args()
    launch = os.path.join(args.bin_dir, "teleop-launch")
    if not os.access(launch, os.X_OK):
        sys.exit(f"stations_wall: no {launch}: build first (deploy/build.sh)")
    os.makedirs(args.out, exist_ok=True)
    # The contact scenario with the hold the benchmark needs.
    scenario = os.path.join(args.out, "contact_wall_plus_x.yaml")
    with open(os.path.join(ROOT, "config/scenarios/contact_wall_plus_x.yaml")) as f:
        text = f.read()
    if not re.search(r"^settle_s: .*$", text, flags=re.M):
        sys.exit("stations_wall: the contact scenario has no settle_s line")
    text = re.sub(r"^settle_s: .*$", f"settle_s: {args.settle_s}", text, flags=re.M)
    if args.wall_stiffness is not None:
        if not re.search(r"stiffness_n_m: [0-9.]+", text):
            sys.exit("stations_wall: the contact scenario has no stiffness_n_m")
        text = re.sub(r"stiffness_n_m: [0-9.]+", f"stiffness_n_m: {args.wall_stiffness:g}", text)
    with open(scenario, "w") as f:
        f.write(text)
    results = []
    for delay in args.delays_ms:
        for passivity in {"both": (False, True), "on": (True,), "off": (False,)}[args.passivity]:
            name = f"rtt{int(delay)}ms_{'on' if passivity else 'off'}"
            run_dir = os.path.join(args.out, name)
            config = os.path.join(args.out, f"{name}.yaml")
            with open(config, "w") as f:
                f.write(deployment_text(delay, passivity, args.max_age_s, args.drift_gain))
            start = time.monotonic()
            done = subprocess.run([launch, "--scenario", scenario,
                                   "--config", config, "--out", run_dir, "--domain-id", str(args.domain_id)],
                                  stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
            if done.returncode != 0:
                sys.exit(f"stations_wall: {name}: teleop-launch exited {done.returncode}:\n{done.stderr[-2000:]}")
            result = {"round_trip_ms": delay, "passivity": passivity, **judge(run_dir)}
            results.append(result)
            runs = len(args.delays_ms) * (2 if args.passivity == "both" else 1)
            print(f"[{len(results)}/{runs}] {name}: {result['verdict']}, deepest "
                  f"{result['deepest_penetration_mm']:.2f} mm, largest force {result['largest_operator_force_n']:.2f} N "
                  f"({time.monotonic() - start:.0f} s)", file=sys.stderr)
    write_results(results, COLUMNS, args.json, args.markdown)


if __name__ == "__main__":
    main()
