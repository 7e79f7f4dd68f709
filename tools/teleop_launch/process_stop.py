"""Stopping a process, in one place (Python side; teleop-launch's C++ one is
ChildProcess::stop): a stop signal, a grace period, then SIGKILL; and what /proc says of a process
(alive, its command line). Used by deploy/netns/netns_run.py, tests/integration/launch_harness.py
and bench/restart/restart_cycles.py."""
import os
import signal
import time


def alive(pid):
    """True while the process exists and is not a zombie."""
    try:
        with open(f"/proc/{pid}/stat") as f:
            stat = f.read()
        return stat[stat.rindex(")") + 2] != "Z"
    except (OSError, ValueError, IndexError):
        return False


def command_lines():
    """{pid: argv} of every process visible now ([] for a kernel thread); one gone while read is left out."""
    found = {}
    for entry in os.listdir("/proc"):
        if not entry.isdigit():
            continue
        try:
            with open(f"/proc/{entry}/cmdline", "rb") as f:
                found[int(entry)] = [a.decode(errors="replace") for a in f.read().split(b"\0") if a]
        except OSError:
            continue
    return found


def stop_process(pid, grace_s, first_signal=signal.SIGTERM, proc=None):
    """Sends first_signal, waits up to grace_s for the process to end, then SIGKILL. `proc`, a
    subprocess.Popen of it, is reaped too. Returns True when it had to be killed."""
    def gone():
        if proc is not None:
            return proc.poll() is not None
        return not alive(pid)

    if gone():
        return False
    try:
        os.kill(pid, first_signal)
    except OSError:
        return False
    deadline = time.monotonic() + grace_s
    while time.monotonic() < deadline:
        if gone():
            return False
        time.sleep(0.05)
    try:
        os.kill(pid, signal.SIGKILL)
    except OSError:
        return False
    if proc is not None:
        proc.wait()
    else:
        while alive(pid):
            time.sleep(0.01)
    return True


def main(argv=None):
    import argparse
    parser = argparse.ArgumentParser(
        description="Stops processes the one way: SIGTERM, up to --grace-s for each to end, then SIGKILL.")
    parser.add_argument("pids", nargs="+", type=int, metavar="PID")
    parser.add_argument("--grace-s", type=float, default=10.0, help="seconds each may take to end (default 10)")
    args = parser.parse_args(argv)
    for pid in args.pids:
        stop_process(pid, args.grace_s)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
