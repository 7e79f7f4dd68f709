#!/usr/bin/python3
"""An open deployment stays on its host (docs/security.md, "Open deployments"; issue 21, item 5).

Two network namespaces joined by a veth pair stand in for two machines of one LAN: the "cell"
host (10.201.0.1) runs the shipped open deployment (config/deployments/local_open.yaml, all three
stations and teleop-launch's recorder, not engaged), the "lan" host (10.201.0.2) runs an
uncredentialed participant (tests/security/security_probe) on the same domain whose own
deployment widens to the network (`open_scope: network`, as any attacker's would). It writes
RESET then ENGAGE, Cartesian commands, joint states and a "slave holding" Status, then reads every
topic. Must hold: it matches no reader and reads nothing; no station engages; the slave does not
move. The same probe on the cell host itself (vacuity: an open deployment is open on its own host)
reads the streams. On the stations that bound every interface, the LAN probe read every stream
and its ENGAGE was taken.

    sudo tests/netns/open_scope_test.py BUILD_BIN_DIR PROBE OUT_DIR [--domain-id N]

Exit 0 pass, 1 fail, 77 skipped (not root or no network namespaces)."""
import argparse
import csv
import json
import os
import shutil
import subprocess
import sys
import time

SKIP = 77
ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.realpath(__file__))))
NS_CELL, NS_LAN = f"teleop_os_cell_{os.getpid()}", f"teleop_os_lan_{os.getpid()}"
CELL_ADDRESS, LAN_ADDRESS = "10.201.0.1", "10.201.0.2"
WRITES = ["operator_command", "cartesian_command", "slave_joint_state", "master_joint_state", "status"]


def ip(*words, check=True):
    return subprocess.run(["ip", *words], capture_output=True, text=True, check=check)


def make_namespaces():
    if os.geteuid() != 0:
        print("SKIP: needs root (network namespaces)")
        sys.exit(SKIP)
    if ip("netns", "add", NS_CELL, check=False).returncode != 0:
        print("SKIP: 'ip netns add' failed: network namespaces unavailable")
        sys.exit(SKIP)
    ip("netns", "add", NS_LAN)
    ip("-n", NS_CELL, "link", "add", "eth0", "type", "veth", "peer", "name", "eth0", "netns", NS_LAN)
    for ns, address in ((NS_CELL, CELL_ADDRESS), (NS_LAN, LAN_ADDRESS)):
        ip("-n", ns, "link", "set", "lo", "up")
        ip("-n", ns, "addr", "add", f"{address}/24", "dev", "eth0")
        ip("-n", ns, "link", "set", "eth0", "up")
        # A default route on the only link, so multicast (discovery) has a way out.
        ip("-n", ns, "route", "add", "default", "dev", "eth0")


def remove_namespaces():
    for ns in (NS_CELL, NS_LAN):
        pids = subprocess.run(["ip", "netns", "pids", ns], capture_output=True, text=True).stdout.split()
        for pid in pids:
            try:
                os.kill(int(pid), 9)
            except (ProcessLookupError, ValueError):
                pass
        ip("netns", "delete", ns, check=False)


def probe(bin_probe, ns, config, domain, extra, log):
    """security_probe in `ns`; its JSON report (last stdout line)."""
    done = subprocess.run(["ip", "netns", "exec", ns, bin_probe, "--config", config, "--domain-id", str(domain),
                           "--seconds", "3", *extra], capture_output=True, text=True, timeout=60)
    with open(log, "a") as f:
        f.write(done.stderr)
    lines = done.stdout.strip().splitlines()
    return json.loads(lines[-1]) if lines else {}


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("bin_dir", help="folder of teleop-launch and the stations")
    parser.add_argument("probe", help="tests/security security_probe executable")
    parser.add_argument("out", help="run folder (emptied)")
    parser.add_argument("--domain-id", type=int, default=176)
    args = parser.parse_args()
    shutil.rmtree(args.out, ignore_errors=True)
    os.makedirs(args.out)
    # The attacker's deployment: open, widened to the network, UDPv4 (nothing of the cell's config).
    lan_config = os.path.join(args.out, "lan_open_network.yaml")
    with open(lan_config, "w") as f:
        f.write(f"base: {os.path.join(ROOT, 'config', 'deployments', 'local_open.yaml')}\n"
                "transport:\n  open_scope: network\n")
    cell_config = os.path.join(ROOT, "config", "deployments", "local_open.yaml")
    failures = []

    def check(ok, text):
        print(("ok: " if ok else "FAIL: ") + text, flush=True)
        if not ok:
            failures.append(text)

    make_namespaces()
    launch = None
    try:
        run_dir = os.path.join(args.out, "run")
        launch = subprocess.Popen(["ip", "netns", "exec", NS_CELL, os.path.join(args.bin_dir, "teleop-launch"),
                                   "--config", cell_config, "--out", run_dir, "--domain-id", str(args.domain_id),
                                   "--no-engage", "--scenario",
                                   os.path.join(ROOT, "config", "scenarios", "demo.yaml")],
                                  stdout=open(os.path.join(args.out, "launch.log"), "w"), stderr=subprocess.STDOUT)
        time.sleep(3.0)  # the stations up and publishing
        log = os.path.join(args.out, "probe.log")
        lan_write = probe(args.probe, NS_LAN, lan_config, args.domain_id, sum((["--write", w] for w in WRITES), []),
                          log)
        lan_read = probe(args.probe, NS_LAN, lan_config, args.domain_id, ["--read"], log)
        cell_read = probe(args.probe, NS_CELL, cell_config, args.domain_id, ["--read"], log)
        code = launch.wait(timeout=90)
        launch = None
        # Nobody engages, so the scenario never finishes: teleop-launch ends the run at its
        # deadline with exit 1; any other end (a crash, a signal) is a failure.
        check(code in (0, 1), f"teleop-launch ran to its end (exit {code}, launch.log)")
        for topic, w in sorted(lan_write.get("write", {}).items()):
            check(w.get("written", 0) > 0 and w.get("max_matched_readers", -1) == 0,
                  f"LAN probe wrote {w.get('written')} {topic} samples, matched {w.get('max_matched_readers')} readers")
        check(len(lan_write.get("write", {})) == len(WRITES), f"LAN probe tried every topic ({lan_write})")
        reads = lan_read.get("read", {})
        check(bool(reads), f"LAN probe read report ({lan_read})")
        for topic, r in sorted(reads.items()):
            check(r.get("created") and r.get("received", -1) == 0, f"LAN probe read {r.get('received')} {topic} samples")
        cell = cell_read.get("read", {})
        check(cell.get("master_joint_state", {}).get("received", 0) > 0 and
              cell.get("slave_joint_state", {}).get("received", 0) > 0,
              f"vacuity: the same probe on the cell host reads the streams ({cell})")
        states = set()
        with open(os.path.join(run_dir, "status.csv"), newline="") as f:
            rows = list(csv.DictReader(f))
        for row in rows:
            states.add((row["station"], row["state"]))
        engaged = sorted(s for s in states if s[1] in ("engaged", "holding"))
        check(rows and not engaged, f"no station engaged ({len(rows)} status rows; engaged/holding: {engaged})")
        check(rows and all(row.get("secured") == "0" for row in rows),
              "every station reports itself unsecured in its Status (status.csv 'secured' = 0)")
        with open(os.path.join(run_dir, "slave_joint_state.csv"), newline="") as f:
            joints = [[float(v) for k, v in row.items() if k.startswith("q")] for row in csv.DictReader(f)]
        moved = max((max(abs(a - b) for a, b in zip(q, joints[0])) for q in joints), default=None)
        check(joints and moved is not None and moved < 1e-6,
              f"the slave did not move ({len(joints)} samples, largest joint change {moved} rad)")
        for name in ("master", "mapper", "slave"):
            with open(os.path.join(run_dir, f"{name}.log")) as f:
                text = f.read()
            check("DDS Security is OFF" in text, f"{name}.log warns that security is off")
    finally:
        if launch is not None:
            launch.kill()
        remove_namespaces()
    print("PASS" if not failures else f"FAILED: {len(failures)} checks")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
