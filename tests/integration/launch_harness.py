"""Runs teleop-launch once (three stations as separate processes on a private DDS domain) and
checks what the run leaves behind: station processes, shared-memory files, logs, exit codes.
Which processes and shared-memory files are the run's comes from teleop-launch's run record
(run.json: processes, shm_files; tools/teleop_launch/run_record.py), not from watching /proc.

Used by test_loopback.py. Every run gets its own DDS domain id, so runs in parallel (ctest -j2)
and other users' runs on the same host do not see each other.
"""
import json
import os
import signal
import subprocess
import sys
import time
import unittest

import numpy as np

HERE = os.path.dirname(os.path.realpath(__file__))
SOURCE_DIR = os.path.dirname(os.path.dirname(HERE))
sys.path.insert(0, os.path.join(SOURCE_DIR, "tools", "report"))
sys.path.insert(0, os.path.join(SOURCE_DIR, "tools", "teleop_launch"))

from recording_report.csv_table import BOOL, INT, FLOAT, STR, read_table  # noqa: E402
import process_stop  # noqa: E402
import shm_files  # noqa: E402
from run_record import STATIONS, RunRecord  # noqa: E402

STATION_EXES = tuple("teleop-" + s for s in STATIONS)
SHM_DIR = shm_files.SHM_DIR


def env_path(name, default=None):
    value = os.environ.get(name, default)
    if value is None:
        raise RuntimeError(f"environment variable {name} is not set (tests/integration/CMakeLists.txt sets it)")
    return value


def work_dir():
    """Where the run folders go: TELEOP_ITEST_WORK_DIR (default ./itest_runs)."""
    return env_path("TELEOP_ITEST_WORK_DIR", os.path.join(os.getcwd(), "itest_runs"))


def side_folder(name):
    """work_dir()/name, made if missing: a folder of the test's own beside LaunchRun's run
    folders (what must outlive a run goes there: LaunchRun empties its folder first)."""
    folder = os.path.join(work_dir(), name)
    os.makedirs(folder, exist_ok=True)
    return folder


def fresh_path(folder, name):
    """folder/name, with an earlier run's file of that name removed: it must not pass for this run's."""
    path = os.path.join(folder, name)
    if os.path.exists(path):
        os.remove(path)
    return path


def read_timed_rows(path, first_value=1):
    """(mono_ns, [float, ...]) of each line of a space-separated log a test's driver or robot
    process wrote: mono_ns first, the values from column first_value on. [] when there is no log."""
    if not os.path.exists(path):
        return []
    with open(path) as f:
        return [(int(p[0]), [float(x) for x in p[first_value:]]) for p in (line.split() for line in f) if p]


def stop_child(proc, timeout_s, sig=signal.SIGINT):
    """Stops a process the test started (subprocess.Popen): sig, then SIGKILL after timeout_s
    (process_stop, the one stop of the launcher's Python side). Returns its exit code."""
    process_stop.stop_process(proc.pid, timeout_s, sig, proc)
    return proc.wait()


# Exit code of a test process some of whose tests were skipped (and none failed): ctest shows the
# test as skipped (SKIP_RETURN_CODE in the CMake registration), not as passed.
SKIP_RETURN_CODE = 77


def unittest_main():
    """unittest.main() whose exit code says 'skipped' (SKIP_RETURN_CODE) when any test was
    skipped and none failed: a Python skip alone exits 0, which ctest counts as passed."""
    program = unittest.main(exit=False)
    result = program.result
    if not result.wasSuccessful():
        sys.exit(1)
    if result.skipped:
        print(f"{len(result.skipped)} test(s) skipped: exit {SKIP_RETURN_CODE}", file=sys.stderr)
        sys.exit(SKIP_RETURN_CODE)
    sys.exit(0)


def open_deployment():
    """The local deployment without DDS Security: config/deployments/local_open.yaml where it
    exists (a tree with DDS Security), else local.yaml (a tree without). Tests of the launcher
    itself and of a participant that holds no credentials (teleop-hostile) run on it."""
    source = os.environ.get("TELEOP_SOURCE_DIR", SOURCE_DIR)
    for name in ("local_open.yaml", "local.yaml"):
        path = os.path.join(source, "config", "deployments", name)
        if os.path.exists(path):
            return path
    raise RuntimeError(f"no config/deployments/local_open.yaml or local.yaml under {source}")


def test_domain_id():
    """The run's DDS domain: TELEOP_ITEST_DOMAIN, moved by TELEOP_TEST_DOMAIN_OFFSET (default 0) so
    that two checkouts testing on one host at once do not share domains."""
    base = int(env_path("TELEOP_ITEST_DOMAIN"))
    return (base + int(os.environ.get("TELEOP_TEST_DOMAIN_OFFSET", "0"))) % 233


def process_table():
    """{pid: (ppid, argv)} of every process visible now."""
    table = {}
    for pid, argv in process_stop.command_lines().items():
        try:
            with open(f"/proc/{pid}/stat") as f:
                stat = f.read()
            ppid = int(stat[stat.rindex(")") + 2:].split()[1])
        except (OSError, ValueError, IndexError):
            continue
        table[pid] = (ppid, argv)
    return table


def is_zombie_or_gone(pid):
    return not process_stop.alive(pid)


def station_processes_of_domain(domain_id):
    """Live teleop-* processes started with --domain-id domain_id (this run's, by construction)."""
    found = []
    for pid, (_, argv) in process_table().items():
        if not argv or os.path.basename(argv[0]) not in STATION_EXES + ("teleop-launch",):
            continue
        for i, arg in enumerate(argv[:-1]):
            if arg == "--domain-id" and argv[i + 1] == str(domain_id) and not is_zombie_or_gone(pid):
                found.append((pid, " ".join(argv)))
    return found


class LaunchRun:
    """One teleop-launch run and what it left behind."""

    def __init__(self, name, scenario, domain_id, events=(), deployment=None, extra_args=(), timeout_s=60.0):
        self.name = name
        self.bin_dir = env_path("TELEOP_BIN_DIR")
        self.source_dir = env_path("TELEOP_SOURCE_DIR", SOURCE_DIR)
        self.out_dir = os.path.join(work_dir(), name)
        self.scenario = scenario if os.path.isabs(scenario) else os.path.join(self.source_dir, scenario)
        self.deployment = (deployment if deployment is None or os.path.isabs(deployment)
                           else os.path.join(self.source_dir, deployment))
        self.domain_id = domain_id
        self.events = list(events)
        self.extra_args = list(extra_args)
        self.timeout_s = timeout_s
        self.returncode = None
        self.stdout = self.stderr = ""
        self.record = RunRecord({})  # run.json, read once the launcher returned
        self.pids = set()           # the launcher and every process it started (run.json)
        self.station_pids = {s: set() for s in STATIONS}  # by station (run.json's processes)
        self.leftover = []          # (pid, argv) alive after the launcher returned
        self.new_shm = {}           # new /dev/shm file -> "ours" (in run.json's shm_files) | "unknown"
        self.timed_out = False

    def command(self):
        cmd = [os.path.join(self.bin_dir, "teleop-launch"), "--scenario", self.scenario, "--out", self.out_dir,
               "--domain-id", str(self.domain_id)]
        if self.deployment:
            cmd += ["--config", self.deployment]
        for event in self.events:
            cmd += ["--at", event]
        return cmd + self.extra_args

    def run(self):
        """Runs teleop-launch once. A secured start whose stations never finish DDS Security
        matching (docs/security.md "Known problems") is started again by teleop-launch itself
        (--start-attempts); run.json's start_attempts says how often, and describe() shows it."""
        self._run_once()
        return self

    def _run_once(self):
        if os.path.isdir(self.out_dir):
            for entry in os.listdir(self.out_dir):  # a previous run's files must not pass for this one's
                path = os.path.join(self.out_dir, entry)
                if os.path.isfile(path):
                    os.remove(path)
        os.makedirs(self.out_dir, exist_ok=True)
        shm_before = shm_files.names()
        stdout_path, stderr_path = (os.path.join(self.out_dir, f"launch.{s}") for s in ("stdout", "stderr"))
        with open(stdout_path, "w") as out, open(stderr_path, "w") as err:
            proc = subprocess.Popen(self.command(), stdout=out, stderr=err)
            deadline = time.monotonic() + self.timeout_s
            while proc.poll() is None:
                if time.monotonic() > deadline:
                    self.timed_out = True
                    self._terminate(proc)
                    break
                time.sleep(0.05)
            self.returncode = proc.wait()
        with open(stdout_path) as f:
            self.stdout = f.read()
        with open(stderr_path) as f:
            self.stderr = f.read()
        time.sleep(0.2)  # let the kernel reap and unlink
        self.record = RunRecord.load(self.out_dir)
        self.pids = {proc.pid} | self.record.pids()
        self.station_pids = self.record.station_pids()
        self.leftover = [(pid, argv) for pid, argv in station_processes_of_domain(self.domain_id)]
        for pid, (_, argv) in process_table().items():
            if pid in self.pids and not is_zombie_or_gone(pid) and argv and pid not in dict(self.leftover):
                self.leftover.append((pid, " ".join(argv)))
        ours = self.record.shm_files()
        self.new_shm = {n: "ours" if n in ours else "unknown" for n in sorted(shm_files.names() - shm_before)}
        return self

    def files_of(self, stations):
        """New /dev/shm files of this run that run.json says the given stations held."""
        held = self.record.shm_files(stations)
        return {n for n, owner in self.new_shm.items() if owner == "ours" and n in held}

    def remove_files_of(self, stations):
        """Removes the files_of(stations) that no live process maps: what a killed station leaves
        (Fast DDS cannot clean up after SIGKILL). Only this run's files, never others'."""
        return shm_files.remove_unused(self.files_of(stations))

    def _terminate(self, proc):
        """A hung run: stop the launcher, then any station of this run it left (by pid only)."""
        process_stop.stop_process(proc.pid, 10.0, signal.SIGINT, proc)
        for pid, _ in station_processes_of_domain(self.domain_id):
            try:
                os.kill(pid, signal.SIGKILL)
            except OSError:
                pass

    # --- what the run wrote
    def path(self, name):
        return os.path.join(self.out_dir, name)

    def run_json(self):
        with open(self.path("run.json")) as f:
            return json.load(f)

    def start_attempts(self):
        """How often teleop-launch started the run (run.json; 1 when it wrote none)."""
        try:
            return RunRecord.load(self.out_dir).start_attempts
        except ValueError:
            return 1

    def log(self, station):
        with open(self.path(f"{station}.log"), errors="replace") as f:
            return f.read()

    def station_status(self, station):
        """(arrival_mono_ns, state, hold_reason, message) of every Status of `station`, in arrival
        order (the recorder's monotonic clock, that of run.json's events' mono_ns)."""
        status = self.table("status.csv", {"t_ns": INT, "station": STR, "state": STR, "hold_reason": STR,
                                           "message": STR, "arrival_mono_ns": INT}, allow_nonfinite=True)
        return sorted((int(a), s, r, m) for a, n, s, r, m in zip(status["arrival_mono_ns"], status["station"],
                                                                  status["state"], status["hold_reason"],
                                                                  status["message"]) if n == station)

    def event_mono_ns(self, prefix):
        """mono_ns of the first run.json event whose text starts with `prefix`; None if none does."""
        for event in self.run_json()["events"]:
            if event["event"].startswith(prefix):
                return int(event["mono_ns"])
        return None

    def table(self, name, schema, extra=None, min_extra=0, allow_nonfinite=False, partial=False):
        """A recorded file by column names (csv_table.read_table); partial=True accepts a last row
        cut short (a killed launcher's recording)."""
        return read_table(self.path(name), schema, extra, min_extra, allow_nonfinite, True, partial)

    def master_ee(self):
        return self.table("master_ee.csv", {"t_ns": INT, "seq": INT, "x": FLOAT, "y": FLOAT, "z": FLOAT,
                                            "joint4_x": FLOAT, "joint4_y": FLOAT, "joint4_z": FLOAT})

    def slave_ee(self):
        return self.table("slave_ee.csv", {"t_ns": INT, "seq": INT, "source_t_ns": INT, "x": FLOAT, "y": FLOAT,
                                           "z": FLOAT, "qw": FLOAT, "qx": FLOAT, "qy": FLOAT, "qz": FLOAT})

    def commands(self):
        from recording_report.csv_table import BOOL
        return self.table("cartesian_command.csv", {"t_ns": INT, "seq": INT, "source_t_ns": INT, "x": FLOAT,
                                                    "y": FLOAT, "z": FLOAT, "engaged": BOOL})

    def status(self):
        return self.table("status.csv", {"t_ns": INT, "station": STR, "state": STR, "message": STR},
                          allow_nonfinite=True)

    def latency(self):
        return self.table("latency.csv", {"t_ns": INT, "seq": INT, "source_t_ns": INT, "e2e_ns": INT})

    def report(self):
        """Runs teleop-report --no-figures on the folder and returns summary.json."""
        script = os.path.join(self.source_dir, "tools", "report", "teleop_report.py")
        done = subprocess.run(["/usr/bin/python3", script, self.out_dir, "--no-figures", "--quiet"],
                              capture_output=True, text=True, timeout=120)
        if done.returncode != 0:
            raise AssertionError(f"teleop-report failed ({done.returncode}): {done.stderr}")
        with open(self.path(os.path.join("report", "summary.json"))) as f:
            return json.load(f)

    def describe(self):
        return (f"run '{self.name}' (domain {self.domain_id}): {' '.join(self.command())}\n"
                f"exit {self.returncode}{' (timed out, stopped by the test)' if self.timed_out else ''}"
                f"{f', after {self.start_attempts()} starts' if self.start_attempts() > 1 else ''}\n"
                f"--- launcher stdout (tail)\n{tail(self.stdout, 12)}--- launcher stderr (tail)\n{tail(self.stderr, 12)}")


class RunAssertions:
    """Look-ups and checks of the test class's run (cls.run_, a LaunchRun), mixed into a
    unittest.TestCase: an event missing from run.json fails the test."""

    def event_ns(self, text):
        """wall_ns of the run.json event whose text is `text`."""
        for event in self.run_.run_json()["events"]:
            if event["event"] == text:
                return int(event["wall_ns"])
        self.fail(f"event {text!r} not in run.json: {self.run_.run_json().get('events')}\n{self.run_.describe()}")

    def event_mono_ns(self, prefix):
        """mono_ns of the first run.json event whose text starts with `prefix`."""
        t = self.run_.event_mono_ns(prefix)
        self.assertIsNotNone(t, f"event {prefix!r} not in run.json\n{self.run_.describe()}")
        return t

    def assert_reset_to_idle_then_engaged(self, slave_status, reset_t, engage_t):
        """The slave's first state after the RESET at reset_t is idle, and the ENGAGE at engage_t
        engages it again. slave_status: its (t, state, ...) rows, t on the clock of reset_t."""
        after_reset = [row[1] for row in slave_status if row[0] > reset_t]
        self.assertTrue(after_reset, "no slave status after the RESET")
        self.assertEqual(after_reset[0], "idle", after_reset[:5])
        self.assertIn("engaged", [row[1] for row in slave_status if row[0] > engage_t],
                      "the slave did not engage again after the RESET")


class LaunchRunCase(RunAssertions, unittest.TestCase):
    """A test class that judges one teleop-launch run, started once for the class (cls.run_):
    NAME (its folder), SCENARIO, DEPLOYMENT (None: teleop-launch's default) and EVENTS (--at). A
    class whose NAME is None is a base of such classes and is skipped."""

    NAME = None
    SCENARIO = None
    DEPLOYMENT = None
    EVENTS = ()

    @classmethod
    def setUpClass(cls):
        if cls.NAME is None:
            raise unittest.SkipTest("base class")
        cls.run_ = cls.launch()

    @classmethod
    def launch(cls):
        """Runs the class's scenario once (again, for a class that retries a run)."""
        return LaunchRun(cls.NAME, cls.SCENARIO, test_domain_id(), events=cls.EVENTS, deployment=cls.DEPLOYMENT).run()

    def info(self):
        return self.run_.describe()


def case_class(class_name, bases, **attributes):
    """A test class made of bases and class attributes only, for the cases that differ in data, not
    in code. Assign it to a module-level class_name: ctest and unittest select classes by name."""
    bases = bases if isinstance(bases, tuple) else (bases,)
    # The caller's module, as a class statement there would have it (unittest names tests by it).
    module = sys._getframe(1).f_globals["__name__"]
    return type(class_name, bases, {"__module__": module, "__qualname__": class_name, **attributes})


def tail(text, lines):
    return "".join(line + "\n" for line in text.splitlines()[-lines:])


def sorted_xyz(table, t_key="t_ns"):
    """(t_ns int64, positions (n, 3)) in time order."""
    order = np.argsort(table[t_key], kind="stable")
    return table[t_key][order], table.stack(["x", "y", "z"])[order]


class Anchors:
    """The mapping as the recorded commands show it: within an anchor, every engaged command's
    target is anchor + C R (p_m(source) - p_m(anchor source)) exactly (eq 4.3), so the change
    between consecutive engaged commands minus C R times the master's change is zero, except where
    the mapper re-anchored (engage after a clutch, or a master stream timeout): there it is the
    offset the re-anchor introduced (the slave's lag, since the mapper anchors at the slave's EE).
    """

    def __init__(self, commands, master_path, scale, rotation, reanchor_threshold_m=1e-5):
        order = np.lexsort((commands["seq"], commands["t_ns"]))
        engaged = np.asarray(commands["engaged"], dtype=bool)[order]
        targets = commands.stack(["x", "y", "z"])[order]
        source = commands["source_t_ns"][order]
        t_ns = commands["t_ns"][order]
        keep = engaged & master_path.covers(source)
        idx = np.nonzero(keep)[0]
        self.source = source[idx]
        self.t_ns = t_ns[idx]
        self.targets = targets[idx]
        mapped = master_path.at(self.source) @ (scale * rotation).T
        step = np.diff(self.targets, axis=0) - np.diff(mapped, axis=0)
        self.offsets = np.vstack([np.zeros(3), step]) if len(idx) else np.zeros((0, 3))
        norms = np.linalg.norm(self.offsets, axis=1)
        self.reanchor_rows = np.nonzero(norms > reanchor_threshold_m)[0]
        # A re-anchor after a clutch has disengaged commands between the two engaged ones.
        self.after_clutch = [bool(np.any(~engaged[idx[i - 1] + 1:idx[i]])) for i in self.reanchor_rows]
        self.largest_continuous_step_m = float(np.max(np.delete(norms, self.reanchor_rows))) if len(norms) else 0.0
        self.cumulative = np.cumsum(np.where((norms > reanchor_threshold_m)[:, None], self.offsets, 0.0), axis=0)
        self.scale, self.rotation, self.master_path = scale, rotation, master_path

    def expected_displacement(self, source_t_ns):
        """Slave EE displacement since the first engaged command that the commands promise at
        master source times source_t_ns (inside the engaged span)."""
        source_t_ns = np.asarray(source_t_ns, dtype=np.int64)
        mapped = (self.master_path.at(source_t_ns) - self.master_path.at(self.source[:1])[0]) @ \
            (self.scale * self.rotation).T
        k = np.clip(np.searchsorted(self.source, source_t_ns, side="right") - 1, 0, len(self.source) - 1)
        return mapped + self.cumulative[k]
