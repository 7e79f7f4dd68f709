#!/usr/bin/python3
"""Runs a scenario with the master station, mapper and slave station on three separate "hosts":
Linux network namespaces joined by veth links to a bridge, over UDPv4 only. Users call it as
deploy/netns/run.sh (which execs this file); see docs/deployment.md ("Test bed: network
namespaces") and --help.

What the run started and left (station pids, exit codes, shared-memory files) is read from
teleop-launch's run record (run.json, tools/teleop_launch/run_record.py); this driver only adds
the namespaces, the per-host deployment files, the optional Discovery Server and intruder, and
netns.json."""
import argparse
import json
import os
import shutil
import signal
import subprocess
import sys
import threading
import time

HERE = os.path.dirname(os.path.realpath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))
sys.path.insert(0, HERE)
sys.path.insert(0, os.path.join(ROOT, "tools", "teleop_launch"))

import make_deployment  # noqa: E402
import process_stop  # noqa: E402
import shm_files  # noqa: E402
from run_record import STATIONS, RunRecord  # noqa: E402

SKIP = 77  # ctest SKIP_RETURN_CODE, automake's "skipped"
HOSTS = ("master", "slave", "console")
ADDRESS = {"master": "10.200.0.1", "slave": "10.200.0.2", "console": "10.200.0.3"}
PROFILES = {"multicast": "udp_multicast.xml", "unicast": "unicast_peers.xml",
            "server": "discovery_server_client.xml"}
# A different impairment seed per participant, so their loss decisions are independent.
SEED_OFFSET = {"master": 0, "mapper": 1, "slave": 2}
LAUNCHER_GRACE_S = 10.0  # teleop-launch stops its stations itself (5 s each at most)
PROCESS_GRACE_S = 3.0

EPILOG = f"""\
Exit codes: 0 run ok; 1 run failed (teleop-launch's code); 2 bad arguments; 124 --timeout hit;
130 interrupted; {SKIP} not root, 'ip netns' unusable, or --impairment netem without netem.

Example:
  sudo deploy/netns/run.sh --scenario config/scenarios/demo.yaml --out /tmp/netns_run \\
       --placement slave --delay-ms 50 --jitter-ms 10 --loss-pct 5
"""

DESCRIPTION = """\
Creates four network namespaces (bridge, master host 10.200.0.1, slave host 10.200.0.2, console
host 10.200.0.3), runs teleop-launch in the console host with each station wrapped into its
host's namespace, UDPv4 only (no shared memory), leaves the recordings in DIR, and always removes
the namespaces, the processes left in them and the /dev/shm/fastrtps_* files the run created
(every exit: end, failure, --timeout, Ctrl-C, SIGTERM)."""


class Skip(Exception):
    """The run cannot happen on this machine: exit SKIP."""


class Interrupted(Exception):
    """SIGINT or SIGTERM."""


def log(text):
    print(f"[netns] {text}", flush=True)


def non_negative(text):
    """A non-negative decimal number, kept as written (it goes into netem and --at arguments)."""
    if not text.replace(".", "", 1).isdigit():
        raise argparse.ArgumentTypeError(f"'{text}' is not a non-negative number")
    return text


def non_negative_int(text):
    if not text.isdigit():
        raise argparse.ArgumentTypeError(f"'{text}' is not a non-negative integer")
    return int(text)


def positive_int(text):
    if not text.isdigit() or int(text) == 0:
        raise argparse.ArgumentTypeError(f"'{text}' is not a positive integer [s]")
    return int(text)


def parse_args(argv):
    parser = argparse.ArgumentParser(prog="deploy/netns/run.sh", description=DESCRIPTION, epilog=EPILOG,
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--scenario", required=True, metavar="FILE", help="scenario file (config/scenarios/*.yaml)")
    parser.add_argument("--out", required=True, metavar="DIR", help="run folder for recordings, logs and per-host files")
    parser.add_argument("--placement", choices=("master", "slave"), default="master",
                        help="host of the mapper (default: master)")
    parser.add_argument("--delay-ms", type=non_negative, metavar="D",
                        help="one-way delay added to the master-host <-> slave-host link [ms]")
    parser.add_argument("--jitter-ms", type=non_negative, default="0", metavar="J",
                        help="jitter around the delay (uniform +- J) [ms] (default 0)")
    parser.add_argument("--loss-pct", type=non_negative, default="0", metavar="P",
                        help="datagram loss on that link [%%] (default 0)")
    parser.add_argument("--seed", type=non_negative_int, default=1, metavar="S",
                        help="seed of the built-in impairment (default 1)")
    parser.add_argument("--impairment", choices=("auto", "netem", "builtin"), default="auto",
                        help="netem on the veths if the kernel has it (auto tries it first), else the "
                             "transport's built-in impairment")
    parser.add_argument("--kill-mapper-at", type=non_negative, metavar="S", help="SIGKILL the mapper S seconds after the engage")
    parser.add_argument("--restart-mapper-at", type=non_negative, metavar="S",
                        help="start it again S seconds after the engage (needs --kill-mapper-at)")
    parser.add_argument("--domain-id", type=non_negative_int, metavar="N", help="DDS domain id (default: the deployment's)")
    parser.add_argument("--at", action="append", default=[], metavar="T=ACTION",
                        help="passed to teleop-launch (repeatable), e.g. '2=estop' or '1=run:COMMAND'; a run: "
                             "command runs on the console host")
    parser.add_argument("--discovery", choices=tuple(PROFILES), default="multicast",
                        help="Fast DDS profile file config/dds/udp_multicast.xml, unicast_peers.xml or "
                             "discovery_server_client.xml (server: runs 'fastdds discovery' on the console host)")
    parser.add_argument("--deployment", metavar="FILE",
                        help="deployment file the per-host files are built on (default "
                             "config/deployments/netns_mapper_on_<placement>.yaml)")
    parser.add_argument("--open", action="store_true",
                        help="no DDS Security (transport.security: open), e.g. to compare with a raw chain")
    parser.add_argument("--bin-dir", metavar="DIR", default=os.environ.get("TELEOP_BIN_DIR", os.path.join(ROOT, "build", "bin")),
                        help="folder of teleop-launch and the stations (default build/bin)")
    parser.add_argument("--intruder", metavar="PROBE",
                        help="also run PROBE (tests/security's security_probe) on the console host without "
                             "credentials (security: open) 2 s after the start: it writes every topic for 3 s, then "
                             "reads every topic for 3 s; reports in DIR/intruder_write.json and DIR/intruder_read.json")
    parser.add_argument("--timeout", type=positive_int, default=120, metavar="S",
                        help="stop the run (and tear down) after S seconds; keep it below any outer timeout "
                             "(ctest kills with SIGKILL, which nothing survives) (default 120)")
    args = parser.parse_args(argv)
    if not os.path.isfile(args.scenario):
        parser.error(f"scenario file '{args.scenario}' not found")
    if args.deployment is not None and not os.path.isfile(args.deployment):
        parser.error(f"deployment file '{args.deployment}' not found")
    if args.restart_mapper_at is not None and args.kill_mapper_at is None:
        parser.error("--restart-mapper-at needs --kill-mapper-at")
    if args.domain_id is not None and args.domain_id > 232:
        parser.error("--domain-id must be an integer 0..232")
    if args.intruder and not os.access(args.intruder, os.X_OK):
        parser.error(f"--intruder '{args.intruder}' is not an executable")
    if any(c.isspace() for c in args.out):
        parser.error("--out must not contain white space (teleop-launch --wrap splits on it)")
    for exe in ("teleop-launch", "teleop-master", "teleop-mapper", "teleop-slave"):
        if not os.access(os.path.join(args.bin_dir, exe), os.X_OK):
            parser.error(f"{args.bin_dir}/{exe} not found: build first (cmake --build build) or pass --bin-dir")
    # Jitter or loss alone impair the link too (with no added delay).
    if args.delay_ms is None and (float(args.jitter_ms) != 0 or float(args.loss_pct) != 0):
        args.delay_ms = "0"
    return args


def ip(*words, check=True):
    """Runs `ip WORDS`; returns its stdout."""
    done = subprocess.run(["ip", *words], capture_output=True, text=True)
    if check and done.returncode != 0:
        raise subprocess.CalledProcessError(done.returncode, ["ip", *words], done.stdout, done.stderr)
    return done.stdout


def namespace_pids(ns):
    return [int(p) for p in ip("netns", "pids", ns, check=False).split()]


def remove_stale_namespaces():
    """A run killed with SIGKILL (e.g. by an outer timeout) cannot tear down. Remove the namespaces
    of such runs: named tl<pid>_*, that pid no longer running, and no process left inside."""
    for line in ip("netns", "list", check=False).splitlines():
        ns = line.split()[0] if line.split() else ""
        owner, _, role = ns[2:].partition("_")
        if not (ns.startswith("tl") and owner.isdigit() and role in ("br",) + HOSTS):
            continue
        if process_stop.alive(int(owner)) or namespace_pids(ns):
            continue
        if subprocess.run(["ip", "netns", "del", ns], capture_output=True).returncode == 0:
            log(f"removed stale namespace {ns} (run {owner} is gone)")


class Testbed:
    """The namespaces, the processes started in them and the files of one run; teardown() undoes
    all of it and is safe to call at any point of the set-up."""

    def __init__(self):
        self.tag = f"tl{os.getpid()}"
        self.ns = {host: f"{self.tag}_{host}" for host in ("br",) + HOSTS}
        self.created = []
        self.launcher = None
        self.discovery_server = None
        self.discovery_server_files = set()
        self.intruder = None
        self.out = None

    # --- network
    def add_namespace(self, ns):
        if subprocess.run(["ip", "netns", "add", ns], capture_output=True).returncode != 0:
            raise Skip(f"'ip netns add {ns}' failed: network namespaces unavailable")
        self.created.append(ns)
        ip("-n", ns, "link", "set", "lo", "up")

    def build_network(self):
        br = self.ns["br"]
        self.add_namespace(br)
        try:
            ip("-n", br, "link", "add", "br0", "type", "bridge")
        except subprocess.CalledProcessError:
            raise Skip("cannot create a bridge in a namespace")
        # Flood multicast to every port: SIMPLE discovery sends to 239.255.0.1 and nobody joins
        # IGMP-wise on a quiet bridge.
        ip("-n", br, "link", "set", "br0", "type", "bridge", "mcast_snooping", "0")
        ip("-n", br, "link", "set", "br0", "up")
        for host in HOSTS:
            ns = self.ns[host]
            self.add_namespace(ns)
            try:
                ip("-n", br, "link", "add", f"v_{host}", "type", "veth", "peer", "name", "eth0", "netns", ns)
            except subprocess.CalledProcessError:
                raise Skip(f"cannot create a veth pair into {ns}")
            ip("-n", br, "link", "set", f"v_{host}", "master", "br0", "up")
            ip("-n", ns, "addr", "add", f"{ADDRESS[host]}/24", "dev", "eth0")
            ip("-n", ns, "link", "set", "eth0", "up")
            # A default route on the only link, so multicast (discovery) has a way out.
            ip("-n", ns, "route", "add", "default", "dev", "eth0")
        log(f"namespaces: {self.ns['master']} ({ADDRESS['master']}), {self.ns['slave']} ({ADDRESS['slave']}), "
            f"{self.ns['console']} ({ADDRESS['console']}), bridge {br}")

    def netem_available(self):
        probe = ["ip", "netns", "exec", self.ns["master"], "tc", "qdisc"]
        if subprocess.run(probe + ["add", "dev", "eth0", "root", "netem", "delay", "1ms"], capture_output=True).returncode:
            return False
        subprocess.run(probe + ["del", "dev", "eth0", "root"], capture_output=True)
        return True

    def add_netem(self, delay_ms, jitter_ms, loss_pct):
        # Egress of each host: every datagram between the two hosts is impaired once per direction.
        for host in ("master", "slave"):
            subprocess.run(["ip", "netns", "exec", self.ns[host], "tc", "qdisc", "add", "dev", "eth0", "root", "netem",
                            "delay", f"{delay_ms}ms", f"{jitter_ms}ms", "loss", f"{loss_pct}%"], check=True)

    def start_discovery_server(self, out):
        if shutil.which("fastdds") is None:
            raise Skip("--discovery server needs the fastdds tool (fastdds-tools)")
        log_file = open(os.path.join(out, "discovery_server.log"), "w")
        self.discovery_server = subprocess.Popen(
            ["ip", "netns", "exec", self.ns["console"], "fastdds", "discovery", "-i", "0", "-l", ADDRESS["console"],
             "-p", "11811"], stdout=log_file, stderr=subprocess.STDOUT)
        time.sleep(1.0)
        if self.discovery_server.poll() is not None:
            with open(os.path.join(out, "discovery_server.log")) as f:
                sys.stderr.write(f.read())
            print("run.sh: the discovery server did not start", file=sys.stderr)
            raise SystemExit(2)
        log(f"discovery server on {ADDRESS['console']}:11811 (pid {self.discovery_server.pid})")

    def discovery_server_pids(self):
        """The fastdds wrapper and its server child (the wrapper does not pass SIGINT/SIGTERM on)."""
        if self.discovery_server is None:
            return []
        children = subprocess.run(["ps", "-o", "pid=", "--ppid", str(self.discovery_server.pid)],
                                  capture_output=True, text=True).stdout.split()
        return [int(p) for p in children] + [self.discovery_server.pid]

    # --- teardown
    def teardown(self):
        if self.launcher is not None:
            process_stop.stop_process(self.launcher.pid, LAUNCHER_GRACE_S, signal.SIGTERM, self.launcher)
        if self.intruder is not None:
            self.intruder.stop()
        record = RunRecord.load(self.out) if self.out else RunRecord({})
        # The stations teleop-launch started (run.json), should any outlive it (only while in the
        # run's namespaces: a recorded pid may since belong to another process).
        ours = {pid for ns in self.created for pid in namespace_pids(ns)}
        for process in record.processes():
            if process["pid"] in ours and process_stop.alive(process["pid"]):
                log(f"{process['name']} (pid {process['pid']}) outlived teleop-launch: stopping it")
                process_stop.stop_process(process["pid"], PROCESS_GRACE_S)
        for pid in self.discovery_server_pids():
            self.discovery_server_files |= shm_files.held_by(pid)
            process_stop.stop_process(pid, PROCESS_GRACE_S)
        if self.discovery_server is not None:
            self.discovery_server.wait()
        # Whatever still runs in our namespaces was started by this run.
        for ns in self.created:
            for pid in namespace_pids(ns):
                process_stop.stop_process(pid, PROCESS_GRACE_S)
        for ns in self.created:
            subprocess.run(["ip", "netns", "del", ns], capture_output=True)
        # The run's shared-memory files that no live process holds: those run.json says the run
        # still left (or held, if teleop-launch did not finish), and the Discovery Server's.
        left = record.shm_left if record.shm_left is not None else record.shm_files()
        shm_files.remove_unused(left | self.discovery_server_files)
        if self.created:
            log(f"removed namespaces {' '.join(self.created)}")
        self.created = []


class Intruder(threading.Thread):
    """An uncredentialed participant on the console host, on the run's domain: 2 s after the start
    it writes every topic (RESET/ENGAGE, Cartesian commands, joint states, a 'slave holding'
    Status) for 3 s, then reads every topic for 3 s."""

    def __init__(self, probe, ns, config, domain_id, out):
        super().__init__(daemon=True)
        self.command = ["ip", "netns", "exec", ns, probe, "--config", config, "--seconds", "3"]
        if domain_id is not None:
            self.command += ["--domain-id", str(domain_id)]
        self.out = out
        self.stopped = threading.Event()
        self.proc = None

    def run(self):
        if self.stopped.wait(2.0):
            return
        with open(os.path.join(self.out, "intruder.log"), "w") as err:
            for name, extra in (("write", ["--write", "operator_command", "--write", "cartesian_command", "--write",
                                           "slave_joint_state", "--write", "master_joint_state", "--write", "status"]),
                                ("read", ["--read"])):
                if self.stopped.is_set():
                    return
                self.proc = subprocess.Popen(self.command + extra, stdout=subprocess.PIPE, stderr=err, text=True)
                output, _ = self.proc.communicate()
                lines = output.strip().splitlines()
                with open(os.path.join(self.out, f"intruder_{name}.json"), "w") as f:
                    f.write((lines[-1] if lines else "") + "\n")

    def stop(self):
        self.stopped.set()
        if self.proc is not None:
            process_stop.stop_process(self.proc.pid, PROCESS_GRACE_S, signal.SIGTERM, self.proc)
        self.join(timeout=PROCESS_GRACE_S + 8)


def link_counters(ns):
    """Packet and byte counters of a host's eth0: evidence that the streams crossed the veths."""
    done = subprocess.run(["ip", "-n", ns, "-s", "-j", "link", "show", "eth0"], capture_output=True, text=True)
    try:
        stats = (json.loads(done.stdout) or [{}])[0].get("stats64", {})
    except ValueError:
        stats = {}
    return {"tx_packets": stats.get("tx", {}).get("packets", 0), "rx_packets": stats.get("rx", {}).get("packets", 0),
            "tx_bytes": stats.get("tx", {}).get("bytes", 0), "rx_bytes": stats.get("rx", {}).get("bytes", 0)}


def run(args, bed):
    if os.geteuid() != 0:
        raise Skip("network namespaces need root (run with sudo)")
    if shutil.which("ip") is None:
        raise Skip("the 'ip' command (iproute2) is not installed")
    os.makedirs(args.out, exist_ok=True)
    out = bed.out = os.path.realpath(args.out)
    scenario = os.path.realpath(args.scenario)
    remove_stale_namespaces()
    bed.build_network()
    ns = bed.ns
    mapper_host = args.placement

    # The built-in impairment acts on what a participant sends, so impair the senders whose
    # streams cross the link: mapper on the master host -> the mapper (commands) and the slave
    # (joint state, status); mapper on the slave host -> the master station (joint state).
    crossing = ("mapper", "slave") if args.placement == "master" else ("master",)
    profiles = os.path.join(ROOT, "config", "dds", PROFILES[args.discovery])
    base = os.path.realpath(args.deployment or os.path.join(ROOT, "config", "deployments",
                                                             f"netns_mapper_on_{args.placement}.yaml"))
    # DDS Security as the deployment says (secured, docs/security.md), except with a discovery
    # server: Fast DDS 2.9 cannot secure those runs, so they go open (trusted test bed only).
    security = "open" if args.discovery == "server" or args.open else "secured"
    if args.discovery == "server":
        log("discovery server: DDS Security off for this run (Fast DDS 2.9 does not combine them)")
    elif args.open:
        log("--open: DDS Security off for this run")

    def deployment(path, impairment=None, open_security=security == "open"):
        make_deployment.write_deployment(base, path, profiles, open_security, impairment)

    impairment_used = "none"
    if args.delay_ms is not None:
        if args.impairment != "builtin" and bed.netem_available():
            impairment_used = "netem"
            bed.add_netem(args.delay_ms, args.jitter_ms, args.loss_pct)
        elif args.impairment == "netem":
            raise Skip("--impairment netem: tc netem is not available on this kernel")
        else:
            if args.impairment != "builtin":
                log("tc netem is not available on this kernel")
            impairment_used = "builtin"  # transport.impairment (docs/impairment.md)

    deployment(os.path.join(out, "deployment_console.yaml"))
    for station in STATIONS:
        path = os.path.join(out, f"deployment_{station}.yaml")
        if impairment_used == "builtin" and station in crossing:
            deployment(path, make_deployment.impairment_section(args.delay_ms, args.jitter_ms, args.loss_pct,
                                                                args.seed + SEED_OFFSET[station]))
        else:
            shutil.copyfile(os.path.join(out, "deployment_console.yaml"), path)

    if args.discovery == "server":
        bed.start_discovery_server(out)

    station_ns = {"master": ns["master"], "mapper": ns[mapper_host], "slave": ns["slave"]}
    launch = [os.path.join(args.bin_dir, "teleop-launch"), "--scenario", scenario, "--out", out,
              "--config", os.path.join(out, "deployment_console.yaml")]
    if args.domain_id is not None:
        launch += ["--domain-id", str(args.domain_id)]
    for station in STATIONS:
        launch += ["--wrap", f"{station}={HERE}/station_exec.sh {station_ns[station]} {out}/deployment_{station}.yaml"]
    if args.kill_mapper_at is not None:
        launch += ["--at", f"{args.kill_mapper_at}=kill:mapper"]
    if args.restart_mapper_at is not None:
        launch += ["--at", f"{args.restart_mapper_at}=start:mapper"]
    for event in args.at:
        launch += ["--at", event]

    info = {
        "placement": args.placement, "discovery": args.discovery, "profiles_file": profiles, "deployment": base,
        "security": security, "intruder": bool(args.intruder),
        "impairment": {"requested": args.delay_ms is not None, "mode": impairment_used,
                       "delay_ms": float(args.delay_ms or 0), "jitter_ms": float(args.jitter_ms),
                       "loss_pct": float(args.loss_pct), "seed": args.seed,
                       "impaired_participants": list(crossing) if impairment_used == "builtin" else []},
        "hosts": {"master": {"namespace": ns["master"], "address": ADDRESS["master"],
                             "stations": ["master"] + (["mapper"] if mapper_host == "master" else [])},
                  "slave": {"namespace": ns["slave"], "address": ADDRESS["slave"],
                            "stations": ["slave"] + (["mapper"] if mapper_host == "slave" else [])},
                  "console": {"namespace": ns["console"], "address": ADDRESS["console"],
                              "stations": ["teleop-launch (recorder, operator console)"]}},
        "kill_mapper_at_s": None if args.kill_mapper_at is None else float(args.kill_mapper_at),
        "restart_mapper_at_s": None if args.restart_mapper_at is None else float(args.restart_mapper_at),
    }
    with open(os.path.join(out, "netns.json"), "w") as f:
        json.dump(info, f, indent=2)

    delay = (f" (delay {args.delay_ms} ms, jitter {args.jitter_ms} ms, loss {args.loss_pct} %)"
             if args.delay_ms is not None else "")
    log(f"placement: mapper on the {args.placement} host; discovery: {args.discovery}; "
        f"impairment: {impairment_used}{delay}")
    bed.launcher = subprocess.Popen(["ip", "netns", "exec", ns["console"]] + launch)
    if args.intruder:
        intruder_config = os.path.join(out, "deployment_intruder.yaml")
        deployment(intruder_config, open_security=True)
        bed.intruder = Intruder(os.path.realpath(args.intruder), ns["console"], intruder_config, args.domain_id, out)
        bed.intruder.start()
        log("intruder (no credentials) on the console host")

    started = time.monotonic()
    while bed.launcher.poll() is None and time.monotonic() - started < args.timeout:
        time.sleep(0.5)
    if bed.launcher.poll() is None:
        print(f"[netns] the run did not end within --timeout {args.timeout} s: stopping it", file=sys.stderr)
        return 124  # teardown stops the launcher and everything in the namespaces
    rc = bed.launcher.returncode
    bed.launcher = None
    if bed.intruder is not None:
        bed.intruder.join()
    info["links"] = {host: link_counters(ns[host]) for host in HOSTS}
    with open(os.path.join(out, "netns.json"), "w") as f:
        json.dump(info, f, indent=2)
    record = RunRecord.load(out)
    log(f"teleop-launch exited with {rc} (result '{record.result}', {record.start_attempts} start(s), "
        f"exit codes {record.exit_codes}); recordings in {out}")
    return rc


def main(argv):
    args = parse_args(argv)

    def interrupt(signum, _frame):
        raise Interrupted(signal.Signals(signum).name)

    signal.signal(signal.SIGINT, interrupt)
    signal.signal(signal.SIGTERM, interrupt)
    bed = Testbed()
    try:
        return run(args, bed)
    except Skip as e:
        print(f"run.sh: SKIP: {e}", file=sys.stderr)
        return SKIP
    except Interrupted:
        print("[netns] interrupted", file=sys.stderr)
        return 130
    finally:
        # No second signal may cut the teardown short (it is bounded by the grace periods).
        signal.signal(signal.SIGINT, signal.SIG_IGN)
        signal.signal(signal.SIGTERM, signal.SIG_IGN)
        bed.teardown()


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
