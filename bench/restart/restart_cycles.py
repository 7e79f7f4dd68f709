#!/usr/bin/python3
"""One restart-recovery run: teleop-launch runs the three stations, one of them (--station) is
killed with SIGKILL and started again --cycles times, and each restart is judged from the
launcher's recording (docs/restart_recovery.md):

  heard   restart -> the first sample of the new process at the recorder (teleop-launch's
          observer participant, which stays up the whole run)
  hears   restart -> the first sign that the new process receives its input:
            mapper  a CartesianCommand made from a master sample stamped after the restart
            slave   a Status of the new slave that counts a received command
            master  a Status of the new master saying 'engaged' (the operator's ENGAGE is sent
                    --engage-after s after the restart, so this is at least that)
  recovered  max(heard, hears): heard again and hearing again
  loop    restart -> the slave applies a command made from a master sample stamped after the
          restart (latency.csv): teleoperation through all three stations again. For a master or
          slave restart it waits for the ENGAGE.

The times are on the launcher's monotonic clock (run.json event mono_ns, the recordings'
arrival_mono_ns), except `loop`, which compares wall-clock stamps of one host. A cycle whose
event did not happen before the next kill has null for it.

While the run goes, a sampler reads every 0.1 s which Fast DDS shared-memory port files each
process of the run maps (and whether the file was removed since: "(deleted)") and which port
lock files it holds (/proc/locks). For each restart it records the ports the new process
listens on, whether they are the killed process's, and which live processes still map a removed
segment of one of those numbers (`stale_writers`): the writers that cannot reach the new process.

Usage:
  restart_cycles.py run --station mapper --cycles 50 --domain-id 201 --out DIR [--deployment F]
                        [--participant-profile P] [--profiles-file F] [--bin-dir DIR]
  restart_cycles.py analyze DIR        (again, on a finished run folder)
Writes DIR/cycles.json. Exit 0 when the run finished (whatever the times), 1 otherwise.
"""
import argparse
import csv
import json
import os
import re
import signal
import subprocess
import sys
import threading
import time

HERE = os.path.dirname(os.path.realpath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))
sys.path.insert(0, os.path.join(ROOT, "tools", "teleop_launch"))
sys.path.insert(0, os.path.join(ROOT, "tools", "report"))
import process_stop  # noqa: E402
from recording_report.parameters import declared_bound, default_number  # noqa: E402

# The stations' declared default rate and the bound of the slave's rate ceiling
# (config/parameters.json, teleop-params --json).
DEFAULT_RATE_HZ = default_number("deployment", "master_station", "rate_hz")
MAX_CYCLE_RATE_BOUND_HZ = declared_bound("deployment", "slave_station", "max_cycle_rate_hz", "max")

SHM_DIR = "/dev/shm"
PORT_SEGMENT = re.compile(r"^fastrtps_port(\d+)$")
PORT_LOCK = re.compile(r"^fastrtps_port(\d+)_el$")
STATIONS = ("master", "mapper", "slave")
SAMPLE_FILES = ("status.csv", "master_joint_state.csv", "cartesian_command.csv", "slave_joint_state.csv")
# What each station writes: its stream and its Status (status.csv rows with its name).
OWN_STREAM = {"master": "master_joint_state.csv", "mapper": "cartesian_command.csv", "slave": "slave_joint_state.csv"}
# The streams of the stations that stay up and must go on while one restarts (the mapper stops
# its commands on purpose while the master is away, so they are not judged in a master restart).
UNDISTURBED = {"master": ("slave_joint_state.csv",), "mapper": ("master_joint_state.csv", "slave_joint_state.csv"),
               "slave": ("master_joint_state.csv", "cartesian_command.csv")}


# --- files of the run -------------------------------------------------------------------------
def write_scenario(path, duration_s, rate_hz):
    """+X/-X legs of 10 s at 1 cm/s, no constraint: the master keeps moving for the whole run
    and stays in the workspace."""
    legs, remaining, sign = [], duration_s, 1.0
    while remaining > 1e-9:
        leg = min(10.0, remaining)
        legs.append(f"  - {{velocity_m_s: [{0.01 * sign:g}, 0.0, 0.0], duration_s: {leg:g}}}")
        remaining -= leg
        sign = -sign
    with open(path, "w") as f:
        f.write("name: restart_cycles\n"
                "description: restart recovery benchmark, +X/-X at 1 cm/s (bench/restart)\n"
                'seed_reference: "none (benchmark)"\n'
                f"time_step_s: {1.0 / rate_hz:g}\nstart_delay_s: 0.5\nsettle_s: 0.5\n"
                "trajectory:\n" + "\n".join(legs) + "\nconstraint: none\n")


def write_deployment(path, base, args):
    """A deployment built on `base` (absolute) changing only what the run asks for."""
    lines = [f"base: {os.path.abspath(base)}", "description: restart recovery benchmark (bench/restart)"]
    transport = []
    if args.profiles_file:
        transport.append(f"  profiles_file: {os.path.abspath(args.profiles_file)}")
        transport.append(f"  qos_file: {os.path.join(ROOT, 'config', 'dds', 'qos.xml')}")
    if args.participant_profile:
        transport.append(f"  participant_profile: {args.participant_profile}")
    if transport:
        lines += ["transport:"] + transport
    if args.rate_hz != DEFAULT_RATE_HZ:
        lines += [f"master_station: {{rate_hz: {args.rate_hz:g}}}",
                  f"slave_station: {{rate_hz: {args.rate_hz:g}, max_cycle_rate_hz: {min(MAX_CYCLE_RATE_BOUND_HZ, 2 * args.rate_hz):g}}}"]
    with open(path, "w") as f:
        f.write("\n".join(lines) + "\n")


def cycle_events(station, cycles, period_s, gap_s, engage_after_s, first_kill_s):
    events = []
    for i in range(cycles):
        kill = first_kill_s + i * period_s
        events.append(f"{kill:g}=kill:{station}")
        events.append(f"{kill + gap_s:g}=start:{station}")
        if station in ("master", "slave"):  # a restarted master or slave waits for the operator
            events.append(f"{kill + gap_s + engage_after_s:g}=engage")
    return events


# --- shared-memory sampler --------------------------------------------------------------------
def run_pids(domain_id, launcher_pid):
    """The launcher and its stations (teleop-* started with --domain-id domain_id)."""
    pids = {launcher_pid}
    for pid, argv in process_stop.command_lines().items():
        if argv and os.path.basename(argv[0]).startswith("teleop-") and "--domain-id" in argv:
            i = argv.index("--domain-id")
            if i + 1 < len(argv) and argv[i + 1] == str(domain_id):
                pids.add(pid)
    return pids


def shm_inodes():
    inodes = {}
    try:
        for entry in os.scandir(SHM_DIR):
            if entry.name.startswith("fastrtps_port"):
                try:
                    st = entry.stat(follow_symlinks=False)
                    inodes[(os.major(st.st_dev), os.minor(st.st_dev), st.st_ino)] = entry.name
                except OSError:
                    pass
    except OSError:
        pass
    return inodes


def held_locks():
    """{pid: [shm file names it holds a lock on]} from /proc/locks."""
    inodes = shm_inodes()
    held = {}
    try:
        with open("/proc/locks") as f:
            for line in f:
                words = line.split()
                if "->" in words:
                    continue
                for i, w in enumerate(words):
                    m = re.fullmatch(r"([0-9a-fA-F]+):([0-9a-fA-F]+):(\d+)", w)
                    if m:
                        key = (int(m.group(1), 16), int(m.group(2), 16), int(m.group(3)))
                        if key in inodes:
                            held.setdefault(int(words[i - 1]), []).append(inodes[key])
                        break
    except OSError:
        pass
    return held


def mapped_ports(pid):
    """{segment name: removed?} of the port segments a process maps."""
    ports = {}
    try:
        with open(f"/proc/{pid}/maps") as f:
            for line in f:
                at = line.find(SHM_DIR + "/fastrtps_port")
                if at < 0:
                    continue
                name = line[at + len(SHM_DIR) + 1:].strip()
                deleted = name.endswith(" (deleted)")
                name = name.replace(" (deleted)", "")
                if PORT_SEGMENT.match(name):
                    ports[name] = ports.get(name, False) or deleted
    except OSError:
        pass
    return ports


def udp_drops_by_inode():
    """{socket inode: datagrams the kernel dropped for it (a full receive buffer)} from /proc/net/udp*."""
    drops = {}
    for table in ("/proc/net/udp", "/proc/net/udp6"):
        try:
            with open(table) as f:
                next(f)
                for line in f:
                    words = line.split()
                    if len(words) >= 13:
                        drops[int(words[9])] = int(words[12])
        except (OSError, StopIteration, ValueError):
            pass
    return drops


def socket_inodes(pid):
    inodes = []
    try:
        for fd in os.listdir(f"/proc/{pid}/fd"):
            try:
                target = os.readlink(f"/proc/{pid}/fd/{fd}")
            except OSError:
                continue
            if target.startswith("socket:["):
                inodes.append(int(target[8:-1]))
    except OSError:
        pass
    return inodes


class ShmSampler(threading.Thread):
    def __init__(self, domain_id, launcher_pid, period_s=0.1):
        super().__init__(daemon=True)
        self.domain_id, self.launcher_pid, self.period_s = domain_id, launcher_pid, period_s
        self.samples = []
        self.stop_event = threading.Event()

    def run(self):
        pids, next_pids = set(), 0.0
        while not self.stop_event.is_set():
            now = time.monotonic()
            if now >= next_pids:
                pids = run_pids(self.domain_id, self.launcher_pid)
                next_pids = now + 0.5
            t = time.monotonic_ns()
            locks = held_locks()
            procs = {}
            for pid in list(pids):
                maps = mapped_ports(pid)
                if maps or pid in locks:
                    procs[str(pid)] = {"maps": maps, "locks": sorted(n for n in locks.get(pid, []) if PORT_LOCK.match(n))}
            drops = udp_drops_by_inode()
            udp = {str(pid): sum(drops.get(i, 0) for i in socket_inodes(pid)) for pid in pids}
            self.samples.append({"mono_ns": t, "procs": procs, "udp_drops": udp})
            self.stop_event.wait(self.period_s)


# --- analysis ---------------------------------------------------------------------------------
def writer_prefix(writer):
    """The GUID prefix of a recorded writer GUID: one per participant, so one per process life
    (with DDS Security the prefix is derived from the certificate and carries no pid)."""
    return writer.split("|")[0] if writer else ""


def read_csv(path):
    try:
        with open(path, newline="") as f:
            return list(csv.DictReader(f))
    except FileNotFoundError:
        return []


def first(values):
    return min(values) if values else None


def since(t_ns, start_ns):
    return None if t_ns is None else round((t_ns - start_ns) / 1e9, 4)


def listen_ports(sample, pid):
    if not sample:
        return []
    return sorted(int(PORT_LOCK.match(n).group(1)) for n in sample["procs"].get(str(pid), {}).get("locks", []))


def station_totals(out_dir):
    """The counters of each station's last log line ("stopped; ... master timeouts 3, ..."), by
    station and counter name, of the last process of each station."""
    totals = {}
    for station in STATIONS:
        try:
            with open(os.path.join(out_dir, f"{station}.log"), errors="replace") as f:
                lines = [line for line in f if "stopped" in line]
        except OSError:
            continue
        counters = {}
        for line in lines:
            for name, value in re.findall(r"([a-z][a-z -]*?) (\d+)(?=[,;]|$)", line.split("stopped", 1)[1].strip()):
                key = name.strip().replace(" ", "_")
                counters[key] = counters.get(key, 0) + int(value)
        totals[station] = counters
    return totals


def analyze(out_dir, samples=None):
    with open(os.path.join(out_dir, "run.json")) as f:
        run = json.load(f)
    with open(os.path.join(out_dir, "bench_run.json")) as f:
        bench = json.load(f)
    if samples is None:
        try:
            with open(os.path.join(out_dir, "shm_samples.json")) as f:
                samples = json.load(f)
        except FileNotFoundError:
            samples = []
    station = bench["station"]
    attempt = run.get("start_attempts", 1)
    lives = [p["pid"] for p in run["processes"] if p["name"] == station and p.get("start", 1) == attempt]
    events = run["events"]
    kills = [e for e in events if e["event"].endswith(f"=kill:{station}")]
    starts = [e for e in events if e["event"].endswith(f"=start:{station}")]
    engages = [e for e in events if e["event"].endswith("=engage")]
    end_mono = max([e["mono_ns"] for e in events] + [0]) + int(bench["period_s"] * 1e9)
    # The station's own samples: its stream and its Status, each with its writer's GUID prefix.
    own = [r for r in read_csv(os.path.join(out_dir, OWN_STREAM[station]))]
    status = read_csv(os.path.join(out_dir, "status.csv"))
    own_status = [r for r in status if r["station"] == station]
    for r in own + own_status:
        r["_prefix"] = writer_prefix(r.get("writer"))
        r["_arrival"] = int(r["arrival_mono_ns"]) if r.get("arrival_mono_ns") else None
    own_rows = sorted((r for r in own + own_status if r["_arrival"] is not None), key=lambda r: r["_arrival"])
    latency = read_csv(os.path.join(out_dir, "latency.csv"))
    others = {name: sorted(int(r["arrival_mono_ns"]) for r in read_csv(os.path.join(out_dir, name)) if r.get("arrival_mono_ns"))
              for name in UNDISTURBED[station]}
    cycles = []
    for i, (kill, start) in enumerate(zip(kills, starts)):
        new_pid = lives[i + 1] if i + 1 < len(lives) else None
        old_pid = lives[i] if i < len(lives) else None
        s_mono, s_wall = start["mono_ns"], start["wall_ns"]
        window_end = kills[i + 1]["mono_ns"] if i + 1 < len(kills) else end_mono
        engage = next((e for e in engages if s_mono <= e["mono_ns"] < window_end), None)

        # The new process's writers: prefixes first seen after the restart (the killed process's
        # were all seen before it).
        seen_before = {r["_prefix"] for r in own_rows if r["_arrival"] < s_mono}
        new_rows = [r for r in own_rows if s_mono <= r["_arrival"] < window_end and r["_prefix"] not in seen_before]

        def of_new(rows, extra=lambda r: True):
            ids = {id(r) for r in rows}
            return [r["_arrival"] for r in new_rows if id(r) in ids and extra(r)]

        heard = first([r["_arrival"] for r in new_rows])
        if station == "mapper":
            hears = first(of_new(own, lambda r: int(r["source_t_ns"]) >= s_wall))
        elif station == "slave":
            hears = first(of_new(own_status, lambda r: int(r["received"] or 0) > 0))
        else:
            hears = first(of_new(own_status, lambda r: r["state"] == "engaged"))
        window_end_wall = s_wall + (window_end - s_mono)
        loop_wall = first([int(r["t_ns"]) for r in latency
                           if s_wall <= int(r["source_t_ns"]) and int(r["t_ns"]) < window_end_wall])
        # The ports of the killed and the new process, and who still maps a removed segment of
        # one of the new process's ports, 0.5 s after the restart (the new process has its ports).
        before = [s for s in samples if s["mono_ns"] < kill["mono_ns"] and str(old_pid) in s["procs"]]
        after = [s for s in samples if s_mono + int(0.5e9) <= s["mono_ns"] < window_end and str(new_pid) in s["procs"]
                 and s["procs"][str(new_pid)]["locks"]]
        old_ports = listen_ports(before[-1] if before else None, old_pid)
        new_ports = listen_ports(after[0] if after else None, new_pid)
        stale = {}
        if after:
            for pid, proc in after[0]["procs"].items():
                if pid == str(new_pid):
                    continue
                removed = sorted(int(PORT_SEGMENT.match(n).group(1)) for n, deleted in proc["maps"].items()
                                 if deleted and int(PORT_SEGMENT.match(n).group(1)) in new_ports)
                if removed:
                    stale[pid] = removed
        # The others' streams from the kill to the next kill: the longest gap between two samples.
        gaps = {}
        for name, arrivals in others.items():
            inside = [t for t in arrivals if kill["mono_ns"] <= t < window_end]
            edges = [kill["mono_ns"]] + inside + [window_end]
            gaps[name.replace(".csv", "")] = round(max(b - a for a, b in zip(edges, edges[1:])) / 1e9, 4)
        # Datagrams the kernel dropped for the run's processes (full receive buffers) from the
        # kill to the next kill: the increase of each process's count between the samples.
        in_cycle = [x for x in samples if kill["mono_ns"] <= x["mono_ns"] < window_end and "udp_drops" in x]
        udp_drops = 0
        if len(in_cycle) >= 2:
            for pid, last in in_cycle[-1]["udp_drops"].items():
                first_seen = next((x["udp_drops"][pid] for x in in_cycle if pid in x["udp_drops"]), last)
                udp_drops += max(0, last - first_seen)
        heard_s, hears_s = since(heard, s_mono), since(hears, s_mono)
        cycles.append({
            "cycle": i + 1, "kill_mono_ns": kill["mono_ns"], "start_mono_ns": s_mono, "old_pid": old_pid, "new_pid": new_pid,
            "engage_after_s": since(engage["mono_ns"], s_mono) if engage else None,
            "window_s": since(window_end, s_mono),
            "heard_s": heard_s, "hears_s": hears_s,
            "recovered_s": None if heard_s is None or hears_s is None else max(heard_s, hears_s),
            "loop_s": since(loop_wall, s_wall),
            "old_ports": old_ports, "new_ports": new_ports,
            "port_reused": bool(set(old_ports) & set(new_ports)), "stale_writers": stale,
            "others_max_gap_s": gaps, "udp_drops": udp_drops,
        })
    result = {"station": station, "bench": bench, "start_attempts": attempt, "result": run.get("result"),
              "exit_codes": run.get("exit_codes"), "station_totals": station_totals(out_dir), "cycles": cycles}
    with open(os.path.join(out_dir, "cycles.json"), "w") as f:
        json.dump(result, f, indent=1)
    return result


# --- run --------------------------------------------------------------------------------------
def run(args):
    os.makedirs(args.out, exist_ok=True)
    bin_dir = os.path.abspath(args.bin_dir)
    # The scenario outlasts the kills; a restarted master plays it again from its start, so the
    # master's runs need one that lasts a cycle (the launcher waits for the master's last life).
    events_s = args.first_kill_s + args.cycles * args.period_s
    duration = (max(args.first_kill_s, args.period_s) + 10.0) if args.station == "master" else events_s + 5.0
    scenario = os.path.join(args.out, "bench_scenario.yaml")
    deployment = os.path.join(args.out, "bench_deployment.yaml")
    write_scenario(scenario, duration, args.rate_hz)
    write_deployment(deployment, args.deployment, args)
    events = cycle_events(args.station, args.cycles, args.period_s, args.gap_s, args.engage_after_s, args.first_kill_s)
    bench = {"station": args.station, "cycles": args.cycles, "period_s": args.period_s, "gap_s": args.gap_s,
             "engage_after_s": args.engage_after_s, "first_kill_s": args.first_kill_s, "rate_hz": args.rate_hz,
             "deployment": os.path.abspath(args.deployment), "participant_profile": args.participant_profile,
             "profiles_file": args.profiles_file, "domain_id": args.domain_id, "label": args.label}
    with open(os.path.join(args.out, "bench_run.json"), "w") as f:
        json.dump(bench, f, indent=1)
    cmd = [os.path.join(bin_dir, "teleop-launch"), "--scenario", scenario, "--config", deployment, "--out", args.out,
           "--domain-id", str(args.domain_id)]
    for e in events:
        cmd += ["--at", e]
    timeout_s = events_s + duration + 120.0
    with open(os.path.join(args.out, "launch.stdout"), "w") as out, open(os.path.join(args.out, "launch.stderr"), "w") as err:
        proc = subprocess.Popen(cmd, stdout=out, stderr=err)
        sampler = ShmSampler(args.domain_id, proc.pid)
        sampler.start()
        interrupted = False
        try:
            proc.wait(timeout=timeout_s)
        except subprocess.TimeoutExpired:
            print(f"restart_cycles: teleop-launch did not finish within {timeout_s:.0f} s; stopping it", file=sys.stderr)
            process_stop.stop_process(proc.pid, 10.0, signal.SIGINT, proc)
        except KeyboardInterrupt:
            interrupted = True
            process_stop.stop_process(proc.pid, 10.0, signal.SIGINT, proc)
        sampler.stop_event.set()
        sampler.join()
    with open(os.path.join(args.out, "shm_samples.json"), "w") as f:
        json.dump(sampler.samples, f)
    if interrupted:
        return 130
    if not os.path.exists(os.path.join(args.out, "run.json")):
        print(f"restart_cycles: no run.json in {args.out} (teleop-launch exit {proc.returncode})", file=sys.stderr)
        return 1
    result = analyze(args.out, sampler.samples)
    recovered = [c["recovered_s"] for c in result["cycles"]]
    done = [r for r in recovered if r is not None]
    print(f"restart_cycles: {args.label or args.station}: {len(result['cycles'])} cycles, recovered in "
          f"{len(done)}; max {max(done) if done else None} s; launcher exit {proc.returncode}")
    return 0 if proc.returncode == 0 else 1


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    sub = parser.add_subparsers(dest="command", required=True)
    r = sub.add_parser("run", help="run the cycles and analyze them")
    r.add_argument("--station", choices=STATIONS, required=True)
    r.add_argument("--cycles", type=int, default=50)
    r.add_argument("--period-s", type=float, default=4.0, help="from one kill to the next")
    r.add_argument("--gap-s", type=float, default=0.3, help="from the kill to the restart")
    r.add_argument("--engage-after-s", type=float, default=0.5, help="restart -> ENGAGE (master and slave)")
    r.add_argument("--first-kill-s", type=float, default=2.0, help="after the launcher's engage")
    r.add_argument("--rate-hz", type=float, default=DEFAULT_RATE_HZ)
    r.add_argument("--deployment", default=os.path.join(ROOT, "config", "deployments", "local.yaml"))
    r.add_argument("--participant-profile", help="participant profile of every station and the launcher")
    r.add_argument("--profiles-file", help="another Fast DDS profiles file (qos.xml stays config/dds's)")
    r.add_argument("--domain-id", type=int, required=True)
    r.add_argument("--bin-dir", required=True)
    r.add_argument("--label", default="")
    r.add_argument("--out", required=True)
    a = sub.add_parser("analyze", help="analyze a finished run folder again")
    a.add_argument("out")
    args = parser.parse_args()
    if args.command == "analyze":
        analyze(args.out)
        return 0
    if args.cycles < 1 or args.period_s <= args.gap_s + args.engage_after_s:
        parser.error("--cycles must be >= 1 and --period-s longer than --gap-s + --engage-after-s")
    return run(args)


if __name__ == "__main__":
    sys.exit(main())
