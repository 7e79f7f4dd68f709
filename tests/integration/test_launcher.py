#!/usr/bin/python3
"""teleop-launch's robustness (issue 9, "the launcher, recorder"): children die with the launcher
and inherit none of its descriptors; the recording is usable up to the moment the launcher was
killed; --station-env reaches one station (libfaketime on the slave's wall clock); the recorder
listens through one more participant when a running station stays unheard, and writes each sample
once (issue 27). Runs on the deployment without DDS Security (launch_harness.open_deployment())
unless a class says otherwise.

    TELEOP_BIN_DIR=build/bin TELEOP_ITEST_DOMAIN=146 /usr/bin/python3 tests/integration/test_launcher.py -v LauncherKilled

Bounds:
- KILL_AT_S = 5 s after the launcher started: start-up (about 1-2 s) plus some seconds of the
  demo scenario, so every file has rows and the flush period (0.5 s) has passed several times.
- CHILDREN_GONE_S = 10 s: the stations get SIGTERM when the launcher dies and stop as on Ctrl-C
  (their stop grace in the launcher is 5 s); a station still alive after 10 s was orphaned.
- PAUSE_AT_S = 1 s, RESUME_AT_S = 8 s (RecorderRejoins): the slave is frozen (SIGSTOP) for 7 s,
  longer than the recorder's first rejoin wait (5 s of silence) plus the 2 s silence bound, and
  resumed 1.5 s before the demo scenario (9.5 s) ends.
- FLUSH_LAG_S = 1.5 s: the recording on disk may lag the kill by one flush period (0.5 s) plus
  the recorder's polling and the machine's scheduling; rows must reach to within that of the kill.
"""
import csv
import os
import signal
import subprocess
import sys
import time
import unittest

sys.path.insert(0, os.path.dirname(os.path.realpath(__file__)))

import launch_harness as lh  # noqa: E402

KILL_AT_S = 5.0
CHILDREN_GONE_S = 10.0
FLUSH_LAG_S = 1.5
PAUSE_AT_S = 1.0
RESUME_AT_S = 8.0
FAKETIME_LIB = "/usr/lib/x86_64-linux-gnu/faketime/libfaketime.so.1"


def fd_targets(pid):
    """{fd: link target} of a process ('socket:[inode]', file paths, ...)."""
    targets = {}
    try:
        for fd in os.listdir(f"/proc/{pid}/fd"):
            try:
                targets[int(fd)] = os.readlink(f"/proc/{pid}/fd/{fd}")
            except OSError:
                pass
    except OSError:
        pass
    return targets


def alive(pid):
    return not lh.is_zombie_or_gone(pid)


class LauncherKilled(unittest.TestCase):
    """teleop-launch killed with SIGKILL mid-run (demo.yaml)."""

    @classmethod
    def setUpClass(cls):
        cls.domain = lh.test_domain_id()
        bin_dir = lh.env_path("TELEOP_BIN_DIR")
        source = lh.env_path("TELEOP_SOURCE_DIR", lh.SOURCE_DIR)
        cls.out = lh.side_folder("launcher_killed")
        for entry in os.listdir(cls.out):
            path = os.path.join(cls.out, entry)
            if os.path.isfile(path):
                os.remove(path)
        command = [os.path.join(bin_dir, "teleop-launch"), "--scenario",
                   os.path.join(source, "config/scenarios/demo.yaml"), "--out", cls.out,
                   "--domain-id", str(cls.domain), "--config", lh.open_deployment()]
        with open(os.path.join(cls.out, "launch.stdout"), "w") as out, \
                open(os.path.join(cls.out, "launch.stderr"), "w") as err:
            cls.launcher = subprocess.Popen(command, stdout=out, stderr=err)
        start = time.monotonic()
        cls.stations = {}
        cls.fds = {}
        while time.monotonic() - start < KILL_AT_S:
            for pid, (ppid, argv) in lh.process_table().items():
                if ppid == cls.launcher.pid and argv and os.path.basename(argv[0]) in lh.STATION_EXES:
                    cls.stations[pid] = os.path.basename(argv[0])
            time.sleep(0.1)
        cls.launcher_fds = fd_targets(cls.launcher.pid)
        cls.fds = {pid: fd_targets(pid) for pid in cls.stations}
        cls.kill_wall_ns = time.time_ns()
        cls.launcher.send_signal(signal.SIGKILL)
        cls.launcher.wait()
        deadline = time.monotonic() + CHILDREN_GONE_S
        while time.monotonic() < deadline and any(alive(p) for p in cls.stations):
            time.sleep(0.1)
        cls.survivors = [(p, cls.stations[p]) for p in cls.stations if alive(p)]
        for pid, _ in cls.survivors:  # never leave them running, whatever the verdict
            try:
                os.kill(pid, signal.SIGKILL)
            except OSError:
                pass
        subprocess.run(["fastdds", "shm", "clean"], capture_output=True)

    def test_three_stations_were_running(self):
        self.assertEqual(sorted(self.stations.values()), sorted(lh.STATION_EXES), self.stations)

    def test_no_station_outlives_the_launcher(self):
        self.assertEqual(self.survivors, [], "stations orphaned by the killed launcher")

    def test_stations_stopped_cleanly(self):
        """They got SIGTERM, not SIGKILL: each logged its stopped line."""
        for station in lh.STATIONS:
            with open(os.path.join(self.out, f"{station}.log"), errors="replace") as f:
                lines = [line for line in f.read().splitlines() if line.strip()]
            self.assertTrue(lines and f"{station} '{station}': stopped" in lines[-1],
                            f"{station}.log does not end with its stopped line: {lines[-3:]}")

    def test_no_inherited_descriptors(self):
        """No station holds the launcher's sockets or recording files (beyond stdin/out/err)."""
        launcher_sockets = {t for fd, t in self.launcher_fds.items() if fd > 2 and t.startswith("socket:")}
        self.assertTrue(launcher_sockets, "the launcher had no sockets: the test would be vacuous")
        for pid, fds in self.fds.items():
            shared = {fd: t for fd, t in fds.items() if fd > 2 and t in launcher_sockets}
            self.assertEqual(shared, {}, f"{self.stations[pid]} inherited the launcher's sockets")
            files = {fd: t for fd, t in fds.items() if fd > 2 and t.startswith(self.out)}
            self.assertEqual(files, {}, f"{self.stations[pid]} holds files of the recording folder")

    def test_run_json_written_early(self):
        run = lh.LaunchRun("launcher_killed", "config/scenarios/demo.yaml", self.domain)
        run.out_dir = self.out
        info = run.run_json()
        self.assertEqual(info["result"], "running")
        self.assertGreater(info["engage_ns"], 0)

    def test_recording_reportable_up_to_the_kill(self):
        run = lh.LaunchRun("launcher_killed", "config/scenarios/demo.yaml", self.domain)
        run.out_dir = self.out
        summary = run.report()
        self.assertGreater(summary["counts"]["master_samples"], 100)
        slave = run.table("slave_joint_state.csv", {"t_ns": lh.INT}, partial=True)
        last_ns = int(max(slave["t_ns"]))
        self.assertLess((self.kill_wall_ns - last_ns) * 1e-9, FLUSH_LAG_S,
                        "the recording ends long before the kill: not flushed periodically")


class StationEnvFaketime(unittest.TestCase):
    """--station-env slave=... runs the slave under libfaketime 1 h ahead (wall clock only): the
    slave's JointState time stamps are 1 h ahead of the master's, so the variables reached it and
    Fast DDS runs under libfaketime. (1 h behind from the start does not work: Fast DDS's
    shared-memory mutexes time out on CLOCK_REALTIME deadlines, which the kernel compares with the
    real clock, and the slave aborts with "Interprocess mutex timeout". A step back after start-up,
    as test_hostile.py's ClockStepOnSlave does, runs.)"""

    @classmethod
    def setUpClass(cls):
        if not os.path.exists(FAKETIME_LIB):
            raise unittest.SkipTest(f"{FAKETIME_LIB} missing (Debian package faketime)")
        env = [f"LD_PRELOAD={FAKETIME_LIB}", "FAKETIME=+3600", "FAKETIME_DONT_FAKE_MONOTONIC=1"]
        args = [a for e in env for a in ("--station-env", "slave=" + e)]
        cls.run_ = lh.LaunchRun("station_env_faketime", "config/scenarios/titan_dls_plus_z.yaml",
                                lh.test_domain_id(), deployment=lh.open_deployment(), extra_args=args).run()

    def test_slave_clock_is_an_hour_ahead(self):
        self.assertEqual(self.run_.returncode, 0, self.run_.describe())
        self.assertEqual(self.run_.run_json()["station_env"]["slave"][1], "FAKETIME=+3600")
        slave = self.run_.table("slave_joint_state.csv", {"t_ns": lh.INT, "arrival_mono_ns": lh.INT})
        master = self.run_.table("master_joint_state.csv", {"t_ns": lh.INT})
        ahead_s = (float(slave["t_ns"][-1]) - float(master["t_ns"][-1])) * 1e-9
        self.assertAlmostEqual(ahead_s, 3600.0, delta=5.0)

    def test_bad_station_env_refused(self):
        run = lh.LaunchRun("station_env_bad", "config/scenarios/demo.yaml", lh.test_domain_id(),
                           deployment=lh.open_deployment(), extra_args=["--station-env", "robot=X=1"],
                           timeout_s=30.0).run()
        self.assertEqual(run.returncode, 2, run.describe())
        self.assertIn("--station-env", run.stderr)
        self.assertEqual(run.station_pids, {s: set() for s in lh.STATIONS}, "a station was started")


class StartAgainWhenNotReady(unittest.TestCase):
    """--start-attempts: a start whose stations are not ready within --startup-timeout (in the
    field, a stalled DDS Security handshake, docs/security.md "Known problems") is stopped whole
    and started again (up to twice more by default). Here the slave's first start only sleeps
    (data/first_start_stalls.sh); the second start runs it, and the run must then be complete."""

    STARTUP_TIMEOUT_S = "5"

    @classmethod
    def setUpClass(cls):
        cls.stall = os.path.join(os.path.dirname(os.path.realpath(__file__)), "data", "first_start_stalls.sh")

    def launch(self, name, attempts):
        work = lh.work_dir()
        os.makedirs(work, exist_ok=True)
        marker = lh.fresh_path(work, name + ".first_start")
        args = ["--startup-timeout", self.STARTUP_TIMEOUT_S, "--start-attempts", str(attempts),
                "--wrap", f"slave={self.stall} {marker}"]
        run = lh.LaunchRun(name, "config/scenarios/titan_dls_plus_z.yaml", lh.test_domain_id(),
                           deployment=lh.open_deployment(), extra_args=args).run()
        self.assertTrue(os.path.exists(marker), "the slave's first start did not happen")
        return run

    def test_second_start_runs_the_scenario(self):
        run = self.launch("start_again", 2)
        self.assertEqual(run.returncode, 0, run.describe())
        self.assertIn("start 1 of 2: stopping everything and starting again", run.stderr)
        record = run.run_json()
        self.assertEqual(record["start_attempts"], 2)
        self.assertEqual(record["result"], "ok")
        self.assertIn("slave 'slave': robot", run.log("slave"), "the slave's second start did not run teleop-slave")
        for pid in run.pids:  # the first start's stalled slave included
            self.assertFalse(alive(pid), f"process {pid} of the run outlived it")
        commands = run.commands()
        self.assertGreater(int(sum(commands["engaged"])), 100, "the second start did not run the scenario")

    def test_one_attempt_fails(self):
        run = self.launch("start_once", 1)
        self.assertEqual(run.returncode, 1, run.describe())
        self.assertIn("stations not ready after", run.stderr)
        self.assertNotIn("starting again", run.stderr)
        self.assertNotIn("slave 'slave': robot", run.log("slave"), "the slave was started a second time")


class SignProtection(unittest.TestCase):
    """transport.security.protection: sign (authenticated, not encrypted) works end to end: the
    default deployment with only that line changed, a PKI made for it by make_pki.sh, a whole
    run. (Fast DDS 2.9.1 does not decode payload MACs on the reliable topics, so sign protects
    the payload through the submessage MAC: deploy/security/pki_documents.py.)"""

    @classmethod
    def setUpClass(cls):
        source = lh.env_path("TELEOP_SOURCE_DIR")
        work = lh.side_folder("sign")
        base = os.path.join(source, "config", "deployments", "local.yaml")
        with open(base) as f:
            cls.base_encrypts = "protection: encrypt" in f.read()
        # The default deployment with only the protection changed (a file built on it).
        cls.deployment = os.path.join(work, "local_sign.yaml")
        with open(cls.deployment, "w") as f:
            f.write(f"base: {base}\ntransport:\n  security:\n    protection: sign\n")
        cls.pki = os.path.join(work, "pki")
        subprocess.run([os.path.join(source, "deploy", "security", "make_pki.sh"), cls.pki, "--deployment",
                        cls.deployment], check=True, capture_output=True, timeout=120)
        previous = os.environ.get("TELEOP_PKI_DIR")
        os.environ["TELEOP_PKI_DIR"] = cls.pki
        try:
            cls.run_ = lh.LaunchRun("sign_protection", "config/scenarios/titan_dls_plus_z.yaml", lh.test_domain_id(),
                                    deployment=cls.deployment).run()
        finally:
            if previous is None:
                os.environ.pop("TELEOP_PKI_DIR")
            else:
                os.environ["TELEOP_PKI_DIR"] = previous

    def test_governance_signs(self):
        self.assertTrue(self.base_encrypts, "local.yaml no longer says 'protection: encrypt'")
        with open(os.path.join(self.pki, "governance.xml")) as f:
            governance = f.read()
        self.assertIn("<metadata_protection_kind>SIGN</metadata_protection_kind>", governance)
        self.assertIn("<discovery_protection_kind>SIGN</discovery_protection_kind>", governance)
        self.assertNotIn("ENCRYPT", governance)

    def test_run_completes_and_follows(self):
        self.assertEqual(self.run_.returncode, 0, self.run_.describe())
        commands = self.run_.commands()
        self.assertGreater(int(sum(commands["engaged"])), 100, self.run_.describe())
        for station in ("master", "mapper", "slave"):
            self.assertNotIn("Error decoding", self.run_.log(station), f"{station} could not decode samples")


class RecorderRejoins(unittest.TestCase):
    """A station that runs but is not heard (the slave frozen by `pause:slave`, as a hung station
    or a participant deaf to it would look) makes the recorder listen through a second
    participant, on the default (secured) deployment; the launch log says so; once the slave runs
    again its rows come in, and every sample is in its file once although two participants
    deliver it."""

    @classmethod
    def setUpClass(cls):
        cls.run_ = lh.LaunchRun("recorder_rejoins", "config/scenarios/demo.yaml", lh.test_domain_id(),
                                events=(f"{PAUSE_AT_S}=pause:slave", f"{RESUME_AT_S}=resume:slave")).run()

    def test_log_says_silent_rejoined_heard_again(self):
        self.assertEqual(self.run_.returncode, 0, self.run_.describe())
        out = self.run_.stdout
        for line in ("no joint state from slave for", "no status from slave for",
                     "the recorder listens through one more participant (2 of 3)",
                     "slave joint state heard again after"):
            self.assertIn(line, out, self.run_.describe())
        self.assertLess(out.index("the recorder listens through one more participant"),
                        out.index("slave joint state heard again"), "joined after the slave was heard again")

    def test_second_participant_delivers_and_rows_are_unique(self):
        recorder = self.run_.record.data["recorder"]
        self.assertEqual(recorder["participants"], 2, recorder)
        # Both participants heard the same writers after the resume: the later copy was dropped.
        self.assertGreater(recorder["duplicates"], 0, recorder)
        for name in ("slave_joint_state.csv", "master_joint_state.csv", "cartesian_command.csv"):
            with open(self.run_.path(name)) as f:
                rows = list(csv.DictReader(f))
            keys = [(r["writer"], r["seq"]) for r in rows]
            self.assertEqual(len(keys), len(set(keys)), f"{name}: a sample written twice")
            self.assertGreater(len(rows), 0, name)

    def test_slave_rows_again_after_resume(self):
        resume = [e for e in self.run_.record.data["events"] if e["event"].endswith("resume:slave")]
        self.assertEqual(len(resume), 1, self.run_.record.data["events"])
        with open(self.run_.path("slave_joint_state.csv")) as f:
            after = [r for r in csv.DictReader(f) if int(r["arrival_mono_ns"]) > resume[0]["mono_ns"]]
        self.assertGreater(len(after), 5, "the slave's joint states were not recorded after it resumed")


if __name__ == "__main__":
    lh.unittest_main()
