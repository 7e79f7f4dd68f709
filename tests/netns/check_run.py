#!/usr/bin/python3
"""Checks one run folder of deploy/netns/run.sh against stated bounds.

    check_run.py DIR [--max-slave-error-m E] [--max-lag-free-m E] [--delay-ms D --jitter-ms J]
                 [--restart] [--robot config/robots/titan.yaml]

Runs tools/report/teleop_report.py DIR --no-figures, then checks summary.json (keys of
docs/report.md), the slave joint velocities of slave_joint_state.csv against the robot file's
velocity_max_deg_s, the link counters of netns.json (the streams really crossed the veth links),
and, with --delay-ms, that the end-to-end latency is consistent with the injected delay.
Prints one line per check; exit 0 when all pass, 1 otherwise.
"""
import argparse
import csv
import json
import math
import os
import random
import subprocess
import sys

import yaml

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))

# Velocity is estimated over windows of at least this length: publish times carry the
# scheduling jitter of a loaded 2-core machine (a late cycle followed by a catch-up cycle puts two
# 10 ms steps a few ms apart), which a sample-to-sample difference would read as a speed-up.
VELOCITY_WINDOW_S = 0.05
# ASSUMPTION: 5 % tolerance on the window estimate for the residual timing error of the window ends.
VELOCITY_TOLERANCE = 1.05


class Checker:
    def __init__(self):
        self.failures = 0

    def check(self, ok, text):
        print(("PASS " if ok else "FAIL ") + text)
        if not ok:
            self.failures += 1


def velocity_limits_rad_s(robot_file):
    with open(robot_file, encoding="utf-8") as f:
        robot = yaml.safe_load(f)
    return [math.radians(j["velocity_max_deg_s"]) for j in robot["joints"]]


def max_window_velocity(path, joints):
    """Largest |dq/dt| per joint over windows >= VELOCITY_WINDOW_S, from consecutive samples of
    one seq run (a restarted station starts a new run; windows do not span it)."""
    with open(path, encoding="utf-8") as f:
        rows = [(int(r["t_ns"]), [float(r["q%d" % (i + 1)]) for i in range(joints)]) for r in csv.DictReader(f)]
    rows.sort(key=lambda r: r[0])
    worst = [0.0] * joints
    j = 0
    for i in range(len(rows)):
        j = max(j, i + 1)
        while j < len(rows) and (rows[j][0] - rows[i][0]) * 1e-9 < VELOCITY_WINDOW_S:
            j += 1
        if j >= len(rows):
            break
        dt = (rows[j][0] - rows[i][0]) * 1e-9
        for k in range(joints):
            worst[k] = max(worst[k], abs(rows[j][1][k] - rows[i][1][k]) / dt)
    return worst, len(rows)


def applied_delays(rng, delay_ms, jitter_ms, commands, period_ms=10.0):
    """One-way delays of the commands a keep-newest reader applies, when `commands` commands are
    sent every period_ms and each is delayed by delay_ms + U(-jitter_ms, jitter_ms): command k is
    applied only if it arrives before every command sent after it."""
    delays = [delay_ms + rng.uniform(-jitter_ms, jitter_ms) for _ in range(commands)]
    applied = []
    earliest_later = float("inf")
    for k in range(commands - 1, -1, -1):
        arrival = k * period_ms + delays[k]
        if arrival < earliest_later:
            applied.append(delays[k])
        earliest_later = min(earliest_later, arrival)
    return applied


def median(values):
    ordered = sorted(values)
    return ordered[len(ordered) // 2]


def expected_applied_median(delay_ms, jitter_ms, samples=100000):
    """Median delay of the applied commands. Seeded Monte Carlo (deterministic); losses do not
    change it (they thin out the overtakers uniformly, a second order effect that only raises the
    median slightly)."""
    return median(applied_delays(random.Random(12345), delay_ms, jitter_ms, samples))


def applied_median_low_quantile(delay_ms, jitter_ms, samples, quantile=0.001, trials=2000):
    """The `quantile` quantile of the median of `samples` applied commands: how far below the
    modelled median a run's sample median falls by chance (for about 450 samples of 50 +- 10 ms,
    the 0.1 % quantile is 1.3 ms below it). Seeded Monte Carlo."""
    rng = random.Random(54321)
    commands = int(samples * 1.25) + 10  # about 84 % of the commands are applied at +-10 ms
    medians = sorted(median(applied_delays(rng, delay_ms, jitter_ms, commands)[:samples])
                     for _ in range(trials))
    return medians[int(quantile * trials)]


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("dir")
    parser.add_argument("--max-slave-error-m", type=float, default=0.004)
    parser.add_argument("--max-lag-free-m", type=float, default=0.002)
    parser.add_argument("--delay-ms", type=float)
    parser.add_argument("--jitter-ms", type=float, default=0.0)
    parser.add_argument("--restart", action="store_true", help="the run killed and restarted the mapper")
    parser.add_argument("--robot", default=os.path.join(ROOT, "config/robots/titan.yaml"))
    parser.add_argument("--intruder", action="store_true",
                        help="the run had an uncredentialed participant on the console host (run.sh --intruder)")
    args = parser.parse_args()
    c = Checker()

    report = subprocess.run(["/usr/bin/python3", os.path.join(ROOT, "tools/report/teleop_report.py"), args.dir,
                             "--no-figures", "--quiet"], capture_output=True, text=True)
    c.check(report.returncode == 0, "teleop_report.py exit code %d %s" % (report.returncode, report.stderr.strip()[-300:]))
    if report.returncode != 0:
        return 1
    with open(os.path.join(args.dir, "report", "summary.json"), encoding="utf-8") as f:
        summary = json.load(f)
    with open(os.path.join(args.dir, "run.json"), encoding="utf-8") as f:
        run = json.load(f)
    with open(os.path.join(args.dir, "netns.json"), encoding="utf-8") as f:
        netns = json.load(f)

    c.check(run.get("result") == "ok", "run.json result '%s'" % run.get("result"))
    c.check(all(code == 0 for name, code in run["exit_codes"].items() if not (args.restart and name == "mapper")),
            "station exit codes %s" % run["exit_codes"])

    # The streams crossed the network: the console host received at least as many datagrams as
    # the recorder recorded samples (UDP only, one sample per datagram at least).
    links = netns.get("links", {})
    recorded = summary["counts"]["master_samples"] + summary["counts"]["slave_samples"]
    console_rx = links.get("console", {}).get("rx_packets", 0)
    c.check(console_rx >= recorded, "console host eth0 received %d packets >= %d recorded samples" % (console_rx, recorded))
    for host in ("master", "slave"):
        tx = links.get(host, {}).get("tx_packets", 0)
        c.check(tx >= summary["counts"]["slave_samples" if host == "slave" else "master_samples"],
                "%s host eth0 sent %d packets" % (host, tx))

    # DDS Security across hosts: the uncredentialed participant's writers matched no station's
    # reader, and its readers got nothing (the tracking checks below show it changed nothing).
    c.check(netns.get("security") in ("secured", "open"), "security mode recorded: %s" % netns.get("security"))
    if args.intruder:
        c.check(netns.get("security") == "secured", "the intruder run is secured")
        for name in ("intruder_write.json", "intruder_read.json"):
            try:
                with open(os.path.join(args.dir, name), encoding="utf-8") as f:
                    probe = json.load(f)
            except (OSError, ValueError) as e:
                c.check(False, "intruder report %s: %s" % (name, e))
                continue
            for topic, w in probe.get("write", {}).items():
                if w.get("created"):
                    c.check(w["written"] > 0 and w["max_matched_readers"] == 0,
                            "intruder wrote %d %s samples, matched %d readers" % (w["written"], topic, w["max_matched_readers"]))
            for topic, r in probe.get("read", {}).items():
                c.check(r["created"] and r["received"] == 0, "intruder read %d %s samples" % (r["received"], topic))

    # Teardown: none of the run's namespaces is left.
    listed = subprocess.run(["ip", "netns", "list"], capture_output=True, text=True).stdout.split()
    left = [h["namespace"] for h in netns["hosts"].values() if h["namespace"] in listed]
    c.check(not left, "namespaces removed after the run %s" % (left or ""))

    st = summary["slave_tracking"]
    c.check(st["available"] and st["samples"] > 100, "slave tracking samples %s" % st["samples"])
    if st["available"]:
        c.check(st["max_m"] <= args.max_slave_error_m,
                "slave tracking max %.2f mm <= %.2f mm (rms %.2f mm)" % (st["max_m"] * 1e3, args.max_slave_error_m * 1e3,
                                                                         st["rms_m"] * 1e3))
    mp = summary["mapping_path"]
    c.check(mp["available"], "mapping path check available")
    if mp["available"]:
        c.check(mp["lag_free_max_m"] <= args.max_lag_free_m,
                "lag-free mapping error max %.2f mm <= %.2f mm" % (mp["lag_free_max_m"] * 1e3, args.max_lag_free_m * 1e3))

    limits = velocity_limits_rad_s(args.robot)
    worst, samples = max_window_velocity(os.path.join(args.dir, "slave_joint_state.csv"), len(limits))
    c.check(samples > 100, "slave joint state samples %d" % samples)
    for k, (v, vmax) in enumerate(zip(worst, limits)):
        c.check(v <= vmax * VELOCITY_TOLERANCE, "slave q%d speed %.1f deg/s <= limit %.0f deg/s" %
                (k + 1, math.degrees(v), math.degrees(vmax)))

    lat = summary["latency"]
    c.check(lat["available"] and lat["samples"] > 50, "latency samples %s" % lat["samples"])
    if args.delay_ms is not None and lat["available"]:
        low = args.delay_ms - args.jitter_ms
        # Every command crossed the link once, held at least delay - jitter (uniform jitter,
        # no reordering bypass): nothing can arrive sooner. 0.5 ms margin for clock reading.
        c.check(lat["min_ms"] >= low - 0.5, "latency min %.1f ms >= delay - jitter %.1f ms" % (lat["min_ms"], low))
        # The median of the applied commands is not the median delay: a command overtaken by a
        # newer one (jitter > the 10 ms period) is dropped by the best-effort keep-last reader,
        # so the survivors are biased toward short delays. expected_applied_median() models it.
        # The stations' pipeline adds to it: two 10 ms loops (mapper, slave: up to a period
        # each) plus scheduling, measured 2-8 ms without impairment: ASSUMPTION bound + 25 ms.
        # The run's median is that of a few hundred samples: its lower bound is the 0.1 %
        # quantile of such a sample median, and 0.5 ms for clock reading.
        expected = expected_applied_median(args.delay_ms, args.jitter_ms)
        low_p50 = applied_median_low_quantile(args.delay_ms, args.jitter_ms, lat["samples"]) - 0.5
        c.check(low_p50 <= lat["p50_ms"] <= expected + 25.0,
                "latency p50 %.1f ms within [%.1f, %.1f] ms (modelled network median of applied commands %.1f ms,"
                " of %d samples >= %.1f ms but one run in 1000)" %
                (lat["p50_ms"], low_p50, expected + 25.0, expected, lat["samples"], low_p50 + 0.5))

    if args.restart:
        events = [e["event"] for e in run.get("events", [])]
        c.check(any(e.endswith("kill:mapper") for e in events) and any(e.endswith("start:mapper") for e in events),
                "events %s" % events)
        kill_ns = next(e["wall_ns"] for e in run["events"] if e["event"].endswith("kill:mapper"))
        start_ns = next(e["wall_ns"] for e in run["events"] if e["event"].endswith("start:mapper"))
        # The property: the slave follows the restarted mapper. latency.csv holds a row for every
        # slave sample that applied a new command (from the slave's own JointState), so it shows
        # the slave applying commands made from master samples taken after the restart even when
        # the console has not yet matched the new mapper (below).
        with open(os.path.join(args.dir, "latency.csv"), encoding="utf-8") as f:
            applied = [r for r in csv.DictReader(f) if int(r["source_t_ns"]) > start_ns]
        c.check(len(applied) > 50, "slave applied %d commands made after the mapper restart" % len(applied))
        if applied:
            first_s = (min(int(r["t_ns"]) for r in applied) - start_ns) * 1e-9
            # Target 2 s (docs/safety.md rule 19); DDS Security's matching in Fast DDS 2.9.1 now
            # and then takes one or two 1-3 s resend rounds (docs/restart_recovery.md): bound 4 s.
            c.check(first_s <= 4.0, "slave applied the restarted mapper's first command %.2f s after its start"
                    " <= 4 s (target 2 s)" % first_s)
        # The console's view of the new mapper: DDS Security's matching of one pair of
        # participants now and then takes several seconds (docs/restart_recovery.md), so the
        # console's recording of the new mapper's commands is reported, not required.
        with open(os.path.join(args.dir, "cartesian_command.csv"), encoding="utf-8") as f:
            after = [r for r in csv.DictReader(f) if int(r["t_ns"]) > start_ns and r["engaged"] == "1"]
        print("NOTE the console recorded %d engaged commands of the restarted mapper%s" %
              (len(after), "" if after else " (the console had not matched it by the end of the run)"))
        with open(os.path.join(args.dir, "slave_joint_state.csv"), encoding="utf-8") as f:
            rows = [r for r in csv.DictReader(f)]
        gap = [r for r in rows if kill_ns < int(r["t_ns"]) < start_ns]
        c.check(len(gap) > 0, "slave kept publishing while the mapper was down (%d samples)" % len(gap))

    print("%s: %d check(s) failed" % (args.dir, c.failures) if c.failures else "%s: all checks passed" % args.dir)
    return 1 if c.failures else 0


if __name__ == "__main__":
    sys.exit(main())
