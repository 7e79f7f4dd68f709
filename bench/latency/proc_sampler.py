#!/usr/bin/python3
"""Samples CPU time and peak memory of the processes of one run until SIGTERM/SIGINT.

A process belongs to the run when its command line holds `--domain-id N` (the run's private
domain, exact token match) and its executable is one of the system's or the benchmark's. Every
--interval seconds it reads utime+stime from /proc/PID/stat and VmHWM from /proc/PID/status.
CPU % of a process = CPU time between its sample at first-seen + --skip-s (start-up excluded)
and its last sample, over the wall time between them (100 % = one core). Writes JSON keyed by
station name (a station's --name; launcher; probe; the baseline's source, relay<i>, sink).
"""
import argparse
import json
import os
import signal
import sys
import time

EXECUTABLES = {
    "teleop-master": "master",
    "teleop-mapper": "mapper",
    "teleop-slave": "slave",
    "teleop-launch": "launcher",
    "teleop_slave_latency_probe": "probe",
    "teleop_dds_pingpong": "pingpong",
}
CLK_TCK = os.sysconf("SC_CLK_TCK")
stop = False


def on_signal(_signum, _frame):
    global stop
    stop = True


def station_of(pid, domain):
    try:
        with open(f"/proc/{pid}/cmdline", "rb") as f:
            argv = [a.decode(errors="replace") for a in f.read().split(b"\0") if a]
    except OSError:
        return None
    if not argv:
        return None
    name = EXECUTABLES.get(os.path.basename(argv[0]))
    if name is None:
        return None
    if not any(argv[i] == "--domain-id" and argv[i + 1] == domain for i in range(len(argv) - 1)):
        return None
    if name in ("slave", "master", "mapper") and "--name" in argv[:-1]:
        name = argv[argv.index("--name") + 1]
    if name == "pingpong":  # baseline chain: source, relay<i>, sink; the orchestrator has no --role
        role = argv[argv.index("--role") + 1] if "--role" in argv[:-1] else "orchestrator"
        index = argv[argv.index("--index") + 1] if role == "relay" and "--index" in argv[:-1] else ""
        name = role + index
    return name


def cpu_ticks(pid):
    with open(f"/proc/{pid}/stat") as f:
        fields = f.read().rsplit(")", 1)[1].split()
    return int(fields[11]) + int(fields[12])  # utime, stime (fields 14, 15 of proc(5))


def vm_hwm_kb(pid):
    with open(f"/proc/{pid}/status") as f:
        for line in f:
            if line.startswith("VmHWM:"):
                return int(line.split()[1])
    return 0


def main():
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--domain-id", required=True)
    parser.add_argument("--out", required=True)
    parser.add_argument("--interval", type=float, default=0.5)
    parser.add_argument("--skip-s", type=float, default=2.0)
    args = parser.parse_args()
    signal.signal(signal.SIGTERM, on_signal)
    signal.signal(signal.SIGINT, on_signal)

    procs = {}  # pid -> {"name", "first", "samples": [(t, ticks)], "hwm"}
    while not stop:
        now = time.monotonic()
        # Every scan looks at every process again: a fork shows its parent's command line until
        # it execs, so a name is only trusted once it stops changing.
        for entry in os.listdir("/proc"):
            if not entry.isdigit():
                continue
            name = station_of(entry, args.domain_id)
            pid = int(entry)
            if name is None:
                if pid in procs and not procs[pid]["samples"]:
                    del procs[pid]
                continue
            if pid not in procs:
                procs[pid] = {"name": name, "first": now, "samples": [], "hwm": 0}
            elif procs[pid]["name"] != name:
                procs[pid] = {"name": name, "first": now, "samples": [], "hwm": 0}  # exec'd: start again
        for pid, p in procs.items():
            try:
                ticks, hwm = cpu_ticks(pid), vm_hwm_kb(pid)
            except (OSError, IndexError, ValueError):
                continue  # exited
            p["samples"].append((now, ticks))
            p["hwm"] = max(p["hwm"], hwm)
        time.sleep(args.interval)

    result = {}
    for pid, p in procs.items():
        samples = p["samples"]
        if len(samples) < 2:
            continue
        start = next((s for s in samples if s[0] >= p["first"] + args.skip_s), samples[0])
        if start is samples[-1]:
            start = samples[0]
        end = samples[-1]
        window = end[0] - start[0]
        cpu_s = (end[1] - start[1]) / CLK_TCK
        name = p["name"]
        while name in result:  # a restarted station keeps both entries
            name += "+"
        result[name] = {
            "pid": pid,
            "cpu_pct": round(100.0 * cpu_s / window, 2) if window > 0 else None,
            "cpu_s": cpu_s,
            "window_s": round(window, 3),
            "cpu_s_total": samples[-1][1] / CLK_TCK,
            "peak_rss_kb": p["hwm"],
        }
    with open(args.out, "w") as f:
        json.dump(result, f, indent=2)
    return 0


if __name__ == "__main__":
    sys.exit(main())
