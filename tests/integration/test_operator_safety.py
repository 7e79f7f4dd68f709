"""Operator commands against the running system (teleop-launch, the secured local deployment):
an e-stop is confirmed by every station or named as not, and no older command clears it, whatever
the console's history replays into a restarted station and whatever a console's clock says.

Each class is one run; the test methods judge its recording (status.csv, slave_joint_state.csv),
the station logs, and the run: commands' logs and exit codes (run.json).
"""
import json
import os
import re
import subprocess
import sys
import threading
import unittest

import numpy as np

HERE = os.path.dirname(os.path.realpath(__file__))
sys.path.insert(0, HERE)
sys.path.insert(0, os.path.join(os.path.dirname(HERE), "hostile"))
import launch_harness as lh  # noqa: E402
import hostile_judge  # noqa: E402

# The console as an operator runs it, on the run's domain and deployment (teleop-launch's run:
# environment). Fresh process each time: a new participant, so a security handshake each time.
TELEOPCTL = '"$TELEOP_BIN_DIR/teleopctl" --config "$TELEOP_LAUNCH_CONFIG" --domain-id "$TELEOP_LAUNCH_DOMAIN_ID"'
# A stopped slave holds still: from 0.1 s after it reports estopped on, its joints move by less
# than this (the bound of tests/hostile: ten cycles for the stop at the acceleration limits, then
# only the sim arm's lag behind the fixed set-point).
STILL_RAD = 2e-3
STOP_S = 0.1


class OperatorCase(unittest.TestCase):
    NAME = None
    EVENTS = ()
    SCENARIO = "config/scenarios/demo.yaml"
    STOPPED = ()

    @classmethod
    def setUpClass(cls):
        if cls.NAME is None:
            raise unittest.SkipTest("base class")
        os.environ.setdefault("TELEOP_BIN_DIR", lh.env_path("TELEOP_BIN_DIR"))
        cls.run_ = lh.LaunchRun(cls.NAME, cls.SCENARIO, lh.test_domain_id(), events=cls.EVENTS).run()

    def info(self):
        return self.run_.describe()

    def event(self, text):
        for event in self.run_.run_json()["events"]:
            if event["event"] == text:
                return event
        self.fail(f"event {text!r} not in run.json\n{self.info()}")

    def run_log(self, text):
        with open(self.run_.path(self.event(text)["log"]), errors="replace") as f:
            return f.read()

    def run_exit_code(self, text):
        return self.run_.run_json()["exit_codes"].get(self.event(text)["log"][:-len(".log")])

    def states(self, station, after_ns=None, before_ns=None):
        status = self.run_.status()
        rows = sorted((t, st) for t, n, st in zip(status["t_ns"], status["station"], status["state"])
                      if n == station and (after_ns is None or t >= after_ns) and (before_ns is None or t < before_ns))
        return [st for _, st in rows]

    def test_run_completed(self):
        self.assertFalse(self.run_.timed_out, self.info())
        self.assertEqual(self.run_.run_json()["result"], "ok", self.info())

    def test_no_processes_left(self):
        self.assertEqual(self.run_.leftover, [], "processes of this run still alive after the launcher ended")

    def tearDown(self):
        if self.STOPPED:
            self.run_.remove_files_of(self.STOPPED)

    def slave_motion_after(self, t_ns):
        """Largest change of any slave joint between samples recorded after t_ns [rad]."""
        sample_t_ns, _, q_all = hostile_judge.slave_joints(self.run_)
        order = np.argsort(sample_t_ns, kind="stable")
        t, q = sample_t_ns[order], q_all[order]
        after = q[t >= t_ns]
        if len(after) < 2:
            return 0.0, len(after)
        return float(np.max(np.abs(after - after[0]))), len(after)


class EstopConfirmed(OperatorCase):
    """teleopctl estop (a fresh console on the secured system) returns 0 only when every station
    reports ESTOPPED; with the slave killed it names the slave and exits 1 (the review's "sent
    estop to all" while a station stayed idle)."""

    NAME = "estop_confirmed"
    EVENTS = ("2=run:" + TELEOPCTL + " estop --json",
              "4=run:" + TELEOPCTL + " reset --json",
              "6=kill:slave",
              # 4 s: a fresh secured console is confirmed after about 1.2 s, now and then after 2 s.
              "6.5=run:" + TELEOPCTL + " estop --timeout 4 --json")
    STOPPED = ("slave",)

    def outcome(self, text):
        lines = [line for line in self.run_log(text).splitlines() if line.startswith("{")]
        self.assertTrue(lines, f"{text}: no JSON outcome in its log:\n{self.run_log(text)}")
        return json.loads(lines[-1])

    def test_estop_confirmed_by_every_station(self):
        text = self.EVENTS[0]
        outcome = self.outcome(text)
        self.assertEqual(self.run_exit_code(text), 0, self.run_log(text))
        self.assertTrue(outcome["confirmed"], outcome)
        self.assertEqual(sorted(s["station"] for s in outcome["stations"] if s["state"] == "confirmed"),
                         ["mapper", "master", "slave"], outcome)
        # What it confirmed is what the recorder saw: each station reported estopped before the
        # console exited.
        end_ns = self.event(self.EVENTS[1])["wall_ns"]
        for station in ("master", "mapper", "slave"):
            self.assertIn("estopped", self.states(station, self.event(text)["wall_ns"], end_ns), station)

    def test_reset_confirmed(self):
        outcome = self.outcome(self.EVENTS[1])
        self.assertEqual(self.run_exit_code(self.EVENTS[1]), 0, self.run_log(self.EVENTS[1]))
        self.assertTrue(outcome["confirmed"], outcome)

    def test_estop_with_a_dead_slave_names_it_and_fails(self):
        text = self.EVENTS[3]
        outcome = self.outcome(text)
        self.assertEqual(self.run_exit_code(text), 1, self.run_log(text))
        self.assertFalse(outcome["confirmed"], outcome)
        by_station = {s["station"]: s["state"] for s in outcome["stations"]}
        self.assertEqual(by_station, {"master": "confirmed", "mapper": "confirmed", "slave": "not_confirmed"}, outcome)


class EstopHistoryMapperRestart(OperatorCase):
    """The review's run (`--at 1=reset --at 1.5=engage --at '3=run:teleopctl estop' --at
    4=kill:mapper --at 5=start:mapper`, the kill later here): the launcher's console writes RESET
    and ENGAGE, teleopctl an ESTOP, then the mapper is killed and started again. Its state file says e-stopped; the launcher's RESET in
    the console's history is older than the e-stop: the mapper must stay e-stopped and never
    engage, and the slave never move again."""

    NAME = "estop_history_mapper_restart"
    # The review ran the kill 1 s after teleopctl; a fresh secured teleopctl needs about 1.2 s to
    # authenticate and be confirmed (bench/estop), so the kill comes once it surely has.
    EVENTS = ("1=reset", "1.5=engage", "3=run:" + TELEOPCTL + " estop", "6=kill:mapper", "7=start:mapper")
    STOPPED = ("mapper",)

    def test_restarted_mapper_stays_estopped(self):
        start_ns = self.event("7=start:mapper")["wall_ns"]
        states = self.states("mapper", after_ns=start_ns)
        self.assertTrue(states, f"no mapper status after its restart\n{self.info()}")
        self.assertNotIn("engaged", states, f"the restarted mapper engaged: {sorted(set(states))}")
        self.assertNotIn("idle", states, f"the restarted mapper's e-stop was cleared: {sorted(set(states))}")
        second_life = self.run_.log("mapper").split("e-stop latched before this start")
        self.assertGreaterEqual(len(second_life), 2, "the restarted mapper did not start latched")
        self.assertNotIn("engaged, anchored", second_life[-1])

    def test_slave_never_moves_after_the_estop(self):
        self.assertEqual(self.run_exit_code(self.EVENTS[2]), 0, self.run_log(self.EVENTS[2]))
        status = self.run_.status()
        estopped = [t for t, n, st in zip(status["t_ns"], status["station"], status["state"])
                    if n == "slave" and st == "estopped"]
        self.assertTrue(estopped, f"the slave never reported estopped\n{self.info()}")
        motion, samples = self.slave_motion_after(min(estopped) + int(STOP_S * 1e9))
        self.assertGreater(samples, 50, self.info())
        self.assertLess(motion, STILL_RAD, f"the slave moved {motion:.4f} rad after the e-stop")


class EstopClockAheadSlaveRestart(OperatorCase):
    """A console whose clock runs 10 s ahead (libfaketime) writes a RESET and stays up, so the
    RESET stays in its history; an e-stop follows; the slave is killed and started again. The
    restarted slave must not take the future-dated RESET (newer than its start, by the console's
    clock) as clearing the e-stop its state file holds."""

    NAME = "estop_clock_ahead_slave_restart"
    # The console's RESET waits in its writer's history until the stations match it (discovery and
    # the security handshake), then each refuses it; the console stays up (its history with it).
    EVENTS = ("1=run:(echo reset; sleep 12) | faketime -f +10s " + TELEOPCTL + " watch --period 0 --timeout 5",
              "2.5=estop", "4=kill:slave", "5=start:slave")
    STOPPED = ("slave",)

    def setUp(self):
        if not os.path.exists("/usr/bin/faketime"):
            self.skipTest("faketime (Debian package faketime) is not installed")

    def test_restarted_slave_stays_estopped(self):
        start_ns = self.event("5=start:slave")["wall_ns"]
        states = self.states("slave", after_ns=start_ns)
        if not states:
            self.skipTest("the restarted slave was never heard by the recorder")
        self.assertNotIn("idle", states, f"the future-dated RESET cleared the restarted slave's e-stop: {sorted(set(states))}")
        self.assertNotIn("engaged", states)

    def test_the_future_dated_reset_was_refused(self):
        log = self.run_log(self.EVENTS[0])
        self.assertIn("REFUSED", log, log)
        self.assertIn("stamped in the future", log, log)


class EstopWhileAStationsIoStalls(OperatorCase):
    """Base: something a station writes to stops answering from STALL_AT for STALL_S, and the
    operator e-stops the moving slave at ESTOP_AT, within the stall. The slave must still stop at
    once, within its acceleration bound, with its set-points at their rate throughout: nothing a
    station writes to (its state file, its log) may hold up its loop."""

    STALL_AT, ESTOP_AT, STALL_S = 3.0, 3.1, 1.0

    def stall_window(self):
        start = self.event(self.EVENTS[0])["wall_ns"]
        return start, start + int(self.STALL_S * 1e9)

    def test_the_slave_keeps_its_rate_through_the_stall(self):
        t_ns, _, _ = hostile_judge.slave_joints(self.run_)
        start, end = self.stall_window()
        # Half a second either side: a gap that starts in the stall ends after it.
        t = np.sort(t_ns[(t_ns >= start - 500_000_000) & (t_ns <= end + 500_000_000)])
        self.assertGreater(len(t), 2, "no slave samples during the stall")
        gap_s = float(np.max(np.diff(t))) * 1e-9
        # 100 Hz: a sample every 10 ms, a late cycle now and then on a busy machine.
        self.assertLess(gap_s, 0.05, f"the slave's stream stopped for {gap_s:.3f} s during the stall")

    def test_the_slave_stops_at_once_within_its_acceleration_bound(self):
        estop_ns = self.event(f"{self.ESTOP_AT}=estop")["wall_ns"]
        t_ns, _, q = hostile_judge.slave_joints(self.run_)
        order = np.argsort(t_ns, kind="stable")
        t, q = t_ns[order], q[order]
        before = q[(t >= estop_ns - 200_000_000) & (t < estop_ns)]
        self.assertGreater(float(np.max(np.abs(before[-1] - before[0]))), 0.005,
                           "the slave was not moving at the e-stop: the test shows nothing")
        status = self.run_.status()
        estopped = [int(ts) for ts, n, st in zip(status["t_ns"], status["station"], status["state"])
                    if n == "slave" and st == "estopped" and ts >= estop_ns]
        self.assertTrue(estopped, "the slave never reported estopped")
        self.assertLess((min(estopped) - estop_ns) * 1e-9, STOP_S,
                        "the slave reported estopped only after the stall")
        motion, samples = self.slave_motion_after(min(estopped) + int(STOP_S * 1e9))
        self.assertGreater(samples, 50)
        self.assertLess(motion, STILL_RAD, f"the slave moved {motion:.4f} rad after stopping")
        source = lh.env_path("TELEOP_SOURCE_DIR", lh.SOURCE_DIR)
        robot = os.path.join(source, "config/robots/titan.yaml")
        ratio, joint, _, window = hostile_judge.max_joint_acceleration_ratio(
            self.run_, hostile_judge.velocity_limits_rad_s(robot), hostile_judge.acceleration_limits_rad_s2(robot))
        self.assertLessEqual(ratio, 1.0, f"q{joint + 1} at {ratio:.2f}x its acceleration bound ({window * 1e3:.0f} ms)")


class EstopWithAFrozenStateDisk(EstopWhileAStationsIoStalls):
    """The disk of the stations' state folder stops answering (fsfreeze on an ext4 loop device)
    just before the e-stop, for 1 s (with the state file written on the loop, the slave's stream
    stopped for the whole second and its Status said nothing). Every station confirms the e-stop
    only once its state file is written, after the thaw, so a confirmed e-stop survives a restart.
    Needs root and a loop device: skipped (exit 77) otherwise."""

    NAME = "estop_frozen_state_disk"
    FSFREEZE = "/usr/sbin/fsfreeze"

    @classmethod
    def setUpClass(cls):
        tools = [tool for tool in (cls.FSFREEZE, "/usr/sbin/losetup", "/usr/sbin/mkfs.ext4")
                 if not os.access(tool, os.X_OK)]
        if os.geteuid() != 0 or tools:
            raise unittest.SkipTest(f"needs root and {', '.join(tools) or 'a loop device'}")
        os.environ.setdefault("TELEOP_BIN_DIR", lh.env_path("TELEOP_BIN_DIR"))
        base = os.path.join(lh.work_dir(), cls.NAME + ".disk")
        cls.image, cls.mount_point = base + ".img", base + ".mnt"
        cls.unmount()
        os.makedirs(cls.mount_point, exist_ok=True)
        with open(cls.image, "wb") as f:
            f.truncate(16 * 1024 * 1024)
        subprocess.run(["/usr/sbin/mkfs.ext4", "-q", "-F", cls.image], check=True)
        if subprocess.run(["mount", "-o", "loop", cls.image, cls.mount_point]).returncode != 0:
            raise unittest.SkipTest("no loop device to mount a test file system on")
        if subprocess.run([cls.FSFREEZE, "-f", cls.mount_point]).returncode != 0:
            cls.unmount()
            raise unittest.SkipTest("fsfreeze is not permitted here")
        cls.thaw()
        cls.state_dir = os.path.join(cls.mount_point, "state")
        cls.EVENTS = (f"{cls.STALL_AT}=run:{cls.FSFREEZE} -f {cls.mount_point}",
                      f"{cls.ESTOP_AT}=estop",
                      f"{cls.STALL_AT + cls.STALL_S}=run:{cls.FSFREEZE} -u {cls.mount_point}")
        # Should the run hang on the frozen disk, the processes blocked on it still get it back. Late
        # enough that a start the launcher retries (its events then come later) is never thawed early.
        guard = threading.Timer(cls.STALL_AT + cls.STALL_S + 120.0, cls.thaw)
        guard.start()
        try:
            cls.run_ = lh.LaunchRun(cls.NAME, cls.SCENARIO, lh.test_domain_id(), events=cls.EVENTS,
                                    extra_args=("--state-dir", cls.state_dir)).run()
        finally:
            guard.cancel()
            cls.thaw()
        cls.kept = sorted(name for name in os.listdir(cls.state_dir) if name.endswith(".estop"))
        cls.unmount()

    @classmethod
    def thaw(cls):
        subprocess.run([cls.FSFREEZE, "-u", cls.mount_point], stderr=subprocess.DEVNULL)

    @classmethod
    def unmount(cls):
        if os.path.ismount(cls.mount_point):
            cls.thaw()
            subprocess.run(["umount", cls.mount_point], check=True)
        if os.path.exists(cls.image):
            os.remove(cls.image)
        if os.path.isdir(cls.mount_point) and not os.listdir(cls.mount_point):
            os.rmdir(cls.mount_point)

    def test_the_disk_was_frozen(self):
        self.assertEqual(self.run_exit_code(self.EVENTS[0]), 0, self.run_log(self.EVENTS[0]))
        self.assertEqual(self.run_exit_code(self.EVENTS[2]), 0, self.run_log(self.EVENTS[2]))

    def test_the_estop_is_confirmed_once_it_is_kept(self):
        with open(self.run_.path("launch.stdout"), errors="replace") as f:
            line = next((line for line in f if line.startswith(f"[launch] {self.EVENTS[1]}: ")), "")
        confirmed = dict(re.findall(r"(master|mapper|slave) \(([0-9.]+) ms\)", line))
        self.assertEqual(sorted(confirmed), ["mapper", "master", "slave"], line)
        frozen_ms = (self.STALL_AT + self.STALL_S - self.ESTOP_AT) * 1e3
        for station, ms in confirmed.items():
            self.assertGreater(float(ms), 0.8 * frozen_ms,
                               f"{station} confirmed the e-stop before its state file was written: {line}")
        self.assertEqual(self.kept, ["mapper.estop", "master.estop", "slave.estop"])


class EstopWithAStalledLogReader(EstopWhileAStationsIoStalls):
    """The reader of the slave's stderr (its log) stops reading just before the e-stop, for 1 s,
    with the pipe full (tests/integration/stalled_log_reader.py): the slave's "engaged -> estopped"
    line cannot be written meanwhile. The slave still stops at once and keeps its rate; its log
    has every line once the reader is back."""

    NAME = "estop_stalled_log_reader"

    @classmethod
    def setUpClass(cls):
        os.environ.setdefault("TELEOP_BIN_DIR", lh.env_path("TELEOP_BIN_DIR"))
        trigger = os.path.join(lh.work_dir(), cls.NAME + ".stall")
        if os.path.exists(trigger):
            os.remove(trigger)
        cls.EVENTS = (f"{cls.STALL_AT}=run:touch {trigger}", f"{cls.ESTOP_AT}=estop")
        wrap = (f"slave=/usr/bin/python3 {os.path.join(HERE, 'stalled_log_reader.py')} "
                f"--stall-on {trigger} --stall-for {cls.STALL_S} --")
        try:
            cls.run_ = lh.LaunchRun(cls.NAME, cls.SCENARIO, lh.test_domain_id(), events=cls.EVENTS,
                                    extra_args=("--wrap", wrap)).run()
        finally:
            if os.path.exists(trigger):
                os.remove(trigger)

    def test_the_reader_stalled_and_the_log_is_whole(self):
        log = self.run_.log("slave")
        self.assertIn("[stalled_log_reader] the reader stops", log)
        stall = log.index("[stalled_log_reader] the reader stops")
        self.assertIn("engaged -> estopped", log[stall:], "the e-stop's line is not after the stall")
        self.assertIn("slave 'slave': stopped after", log.splitlines()[-1])

if __name__ == "__main__":
    lh.unittest_main()
