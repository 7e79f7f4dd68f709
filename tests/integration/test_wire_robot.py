#!/usr/bin/python3
"""The Titan behind a wire (docs/drivers.md "The wire"; issue 23), with the real processes:
teleop-robot-sim owns the arm and serves it over UDP; the slave station drives it through the
UDP driver plugin on the default (secured) deployment local_titan_wire.yaml, moved to a port of
this test's own.

    TELEOP_BIN_DIR=build/bin TELEOP_ITEST_DOMAIN=163 /usr/bin/python3 tests/integration/test_wire_robot.py -v

RobotKilledAndRestarted: the robot process is killed (SIGKILL) mid-motion, then started again with
the arm elsewhere (as if moved while it was down). Properties:
- the slave reports STATION_FAULT (driver_fault, "stale measurement") within DETECT_S of the kill:
  the bound is slave_station.driver_max_age_s (0.05 s) plus a control cycle and the time the
  Status takes to the recorder;
- the restarted robot receives no Command until the operator's RESET (the station does not drive
  an arm it has not been told to take again);
- after the RESET its first Command is the arm where the restarted robot has it (never driven
  back), the slave is idle, and the next ENGAGE engages it again and Commands flow.
ImpairedLink: the robot's States are lost, duplicated, reordered, corrupted and sent 20 ms late
(5 % each): the driver drops the corrupt and the stale copies (its counters say so), the slave
follows the whole run without a fault (20 ms is within driver_max_age_s, 0.05 s).
"""
import os
import signal
import subprocess
import sys
import time
import unittest

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.realpath(__file__)))

import launch_harness as lh  # noqa: E402

KILL_S = 2.0
RESTART_S = 3.0
RESET_S = 4.5
ENGAGE_AGAIN_S = 5.0
DETECT_S = 0.3
RESTART_START_DEG = [5, 40, -85, 45, 5, 0]  # titan.yaml's initial_deg [0, 45, -90, 45, 0, 0] moved


def port_of_test():
    return 40000 + lh.test_domain_id()


def write_deployment(folder, port):
    source = lh.env_path("TELEOP_SOURCE_DIR", lh.SOURCE_DIR)
    path = os.path.join(folder, "wire.yaml")
    with open(path, "w") as f:
        f.write(f"base: {os.path.join(source, 'config', 'deployments', 'local_titan_wire.yaml')}\n"
                f"slave_station:\n  driver_params:\n    robot: 127.0.0.1:{port}\n    connect_timeout_s: 2.0\n")
    return path


def robot_command(port, *extra):
    bin_dir = lh.env_path("TELEOP_BIN_DIR")
    source = lh.env_path("TELEOP_SOURCE_DIR", lh.SOURCE_DIR)
    return [os.path.join(bin_dir, "teleop-robot-sim"), "--robot", os.path.join(source, "config", "robots", "titan.yaml"),
            "--port", str(port), *extra]


def read_commands(path):
    """(mono_ns, [q1..q6]) of each Command a robot process applied."""
    if not os.path.exists(path):
        return []
    with open(path) as f:
        return [(int(p[0]), [float(x) for x in p[2:]]) for p in (line.split() for line in f) if p]


class WireRun(unittest.TestCase):
    NAME = None
    EVENTS = ()
    ROBOT_ARGS = ()

    @classmethod
    def setUpClass(cls):
        if cls.NAME is None:
            raise unittest.SkipTest("base class")
        work = lh.env_path("TELEOP_ITEST_WORK_DIR", os.path.join(os.getcwd(), "itest_runs"))
        cls.folder = os.path.join(work, cls.NAME + "_robot")  # not the run folder: the harness empties that
        os.makedirs(cls.folder, exist_ok=True)
        cls.port = port_of_test()
        cls.first_log = os.path.join(cls.folder, "commands_first.log")
        cls.second_log = os.path.join(cls.folder, "commands_second.log")
        for log in (cls.first_log, cls.second_log):
            if os.path.exists(log):
                os.remove(log)
        cls.robot_out = open(os.path.join(cls.folder, "robot.log"), "w")
        cls.robot = subprocess.Popen(robot_command(cls.port, "--command-log", cls.first_log, *cls.ROBOT_ARGS),
                                     stdout=cls.robot_out, stderr=subprocess.STDOUT)
        time.sleep(0.3)
        try:
            cls.run_ = lh.LaunchRun(cls.NAME, "config/scenarios/demo.yaml", lh.test_domain_id(),
                                    deployment=write_deployment(cls.folder, cls.port),
                                    events=tuple(e.format(pid=cls.robot.pid, cls=cls) for e in cls.EVENTS)).run()
        finally:
            if cls.robot.poll() is None:
                cls.robot.send_signal(signal.SIGTERM)
                cls.robot.wait(timeout=10)
            cls.robot_out.close()

    def slave_status(self):
        return self.run_.station_status("slave")

    def event_mono_ns(self, prefix):
        t = self.run_.event_mono_ns(prefix)
        self.assertIsNotNone(t, f"event {prefix!r} not in run.json\n{self.run_.describe()}")
        return t

    def test_run_completed_on_the_wire(self):
        self.assertEqual(self.run_.returncode, 0, self.run_.describe())
        self.assertIn("driver plugin udp (", self.run_.log("slave"))


class RobotKilledAndRestarted(WireRun):
    NAME = "wire_robot_killed"
    EVENTS = (f"{KILL_S}=run:kill -KILL {{pid}}",
              f"{RESTART_S}=run:exec " + " ".join(robot_command(port_of_test(), "--start-deg",
                                                                ",".join(str(d) for d in RESTART_START_DEG),
                                                                "--duration-s", "7", "--command-log", "{cls.second_log}")),
              f"{RESET_S}=reset", f"{ENGAGE_AGAIN_S}=engage")

    def test_kill_is_detected_within_the_bound(self):
        kill_mono = self.event_mono_ns(f"{KILL_S}=run:kill")
        faults = [row for row in self.slave_status() if row[1] == "fault"]
        self.assertTrue(faults, f"the slave never reported a fault\n{self.run_.describe()}")
        t, _, reason, message = faults[0]
        self.assertEqual(reason, "driver_fault")
        self.assertIn("stale measurement", message)
        self.assertGreater(t, kill_mono, "a fault before the robot was killed")
        self.assertLess((t - kill_mono) * 1e-9, DETECT_S, f"detected {(t - kill_mono) * 1e-9:.3f} s after the kill")
        before = [c for c in read_commands(self.first_log) if c[0] < kill_mono]
        self.assertGreater(len(before), 20, "the robot had hardly been commanded before the kill: vacuous")

    def test_restarted_robot_gets_nothing_until_reset_then_starts_where_it_is(self):
        reset_mono = self.event_mono_ns(f"{RESET_S}=reset")
        commands = read_commands(self.second_log)
        self.assertTrue(commands, f"the restarted robot got no Command at all\n{self.run_.describe()}")
        self.assertGreaterEqual(commands[0][0], reset_mono, "a Command reached the restarted robot before the RESET")
        np.testing.assert_allclose(commands[0][1], np.radians(RESTART_START_DEG), atol=1e-6,
                                   err_msg="the first Command after the RESET is not where the arm is")
        engage_mono = self.event_mono_ns(f"{ENGAGE_AGAIN_S}=engage")
        states = [state for t, state, _, _ in self.slave_status() if t > reset_mono]
        self.assertTrue(states, "no slave status after the RESET")
        self.assertEqual(states[0], "idle", states[:5])
        self.assertIn("engaged", [state for t, state, _, _ in self.slave_status() if t > engage_mono])
        self.assertGreater(len([c for c in commands if c[0] > engage_mono]), 50, "Commands did not flow again")


class ImpairedLink(WireRun):
    NAME = "wire_impaired"
    ROBOT_ARGS = ("--impair", "loss=0.05,duplicate=0.05,reorder=0.05,corrupt=0.05,late=0.05,late_ms=20,seed=3")

    def test_follows_without_a_fault_and_drops_the_bad_states(self):
        states = [state for _, state, _, _ in self.slave_status()]
        self.assertIn("engaged", states)
        self.assertNotIn("fault", states, [r for r in self.slave_status() if r[1] == "fault"][:3])
        line = [l for l in self.run_.log("slave").splitlines() if l.startswith("udp driver")]
        self.assertEqual(len(line), 1, self.run_.log("slave")[-2000:])
        words = line[0].split()
        corrupt = int(words[words.index("corrupt,") - 1])
        old = int(words[words.index("old") - 1])
        self.assertGreater(corrupt, 0, line[0])
        self.assertGreater(old, 0, line[0])
        robot_log = open(os.path.join(self.folder, "robot.log")).read()
        self.assertRegex(robot_log, r"late [1-9]", "no State was sent late: vacuous")
        commands = read_commands(self.first_log)
        q = np.array([c[1] for c in commands])
        self.assertGreater(float(np.max(np.abs(q - q[0]))), 0.05, "the arm hardly moved: vacuous")


if __name__ == "__main__":
    lh.unittest_main()
