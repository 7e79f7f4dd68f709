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
MasterDeviceOnTheWire: the master station reads a master device behind the wire (teleop-robot-sim
--replay: the WAM playing a trajectory written by the test, as under an operator's hand) through
teleop_master_udp; the device is killed mid-run. Properties:
- every master joint state the station published is a row of the device's trajectory (within the
  recording's digits), and the master moved: the station publishes what the device measures;
- the mapper and slave engage and the slave follows while the device plays;
- after the kill the master reports its driver fault ("stale measurement") within DETECT_S,
  publishes no joint state later than DETECT_S after it, and the slave holds (moves less than
  HOLD_RAD from the kill + SETTLE_S on: the mapper's master timeout stops the commands).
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
DEVICE_KILL_S = 6.0
SETTLE_S = 1.0
HOLD_RAD = 1e-3
WAM_INITIAL_DEG = [0, 0, 0, 90, 0, 45, 0]  # config/robots/wam.yaml initial_deg


def port_of_test():
    return 40000 + lh.test_domain_id()


def write_deployment(folder, port, deployment="local_titan_wire.yaml", station="slave_station"):
    source = lh.env_path("TELEOP_SOURCE_DIR", lh.SOURCE_DIR)
    path = os.path.join(folder, "wire.yaml")
    with open(path, "w") as f:
        f.write(f"base: {os.path.join(source, 'config', 'deployments', deployment)}\n"
                f"{station}:\n  driver_params:\n    robot: 127.0.0.1:{port}\n    connect_timeout_s: 2.0\n")
    return path


def robot_command(port, *extra, robot="titan.yaml"):
    bin_dir = lh.env_path("TELEOP_BIN_DIR")
    source = lh.env_path("TELEOP_SOURCE_DIR", lh.SOURCE_DIR)
    return [os.path.join(bin_dir, "teleop-robot-sim"), "--robot", os.path.join(source, "config", "robots", robot),
            "--port", str(port), *extra]


def write_device_trajectory(path, seconds=14.0, rate_hz=100.0):
    """A WAM trajectory as an operator's hand might make it: base yaw +-8 deg and elbow +-10 deg at
    0.1 Hz around wam.yaml's initial pose (well inside the limits and velocities). CSV
    t_ns,seq,q1..q7, as teleop-launch records master_joint_state.csv. Returns the joints [rad]."""
    t = np.arange(0.0, seconds, 1.0 / rate_hz)
    q = np.tile(np.radians(WAM_INITIAL_DEG), (len(t), 1))
    q[:, 0] += np.radians(8.0) * np.sin(2 * np.pi * 0.1 * t)
    q[:, 3] -= np.radians(10.0) * np.sin(2 * np.pi * 0.1 * t)
    with open(path, "w") as f:
        f.write("t_ns,seq," + ",".join(f"q{j}" for j in range(1, 8)) + "\n")
        for i, (ti, qi) in enumerate(zip(t, q)):
            f.write(f"{1_000_000_000 + int(round(ti * 1e9))},{i}," + ",".join(f"{v:.12f}" for v in qi) + "\n")
    return q


def read_commands(path):
    """(mono_ns, [q1..q6]) of each Command a robot process applied (its lines: mono_ns seq q1..q6)."""
    return lh.read_timed_rows(path, first_value=2)


class WireRun(lh.RunAssertions, unittest.TestCase):
    NAME = None
    EVENTS = ()
    ROBOT_ARGS = ()
    ROBOT = "titan.yaml"
    DEPLOYMENT = "local_titan_wire.yaml"
    STATION = "slave_station"

    @classmethod
    def prepare(cls):
        """Anything the robot process needs before it starts; its extra arguments."""
        return cls.ROBOT_ARGS

    @classmethod
    def setUpClass(cls):
        if cls.NAME is None:
            raise unittest.SkipTest("base class")
        cls.folder = lh.side_folder(cls.NAME + "_robot")
        cls.port = port_of_test()
        cls.first_log = lh.fresh_path(cls.folder, "commands_first.log")
        cls.second_log = lh.fresh_path(cls.folder, "commands_second.log")
        cls.robot_out = open(os.path.join(cls.folder, "robot.log"), "w")
        cls.robot = subprocess.Popen(robot_command(cls.port, "--command-log", cls.first_log, *cls.prepare(),
                                                   robot=cls.ROBOT),
                                     stdout=cls.robot_out, stderr=subprocess.STDOUT)
        time.sleep(0.3)
        try:
            cls.run_ = lh.LaunchRun(cls.NAME, "config/scenarios/demo.yaml", lh.test_domain_id(),
                                    deployment=write_deployment(cls.folder, cls.port, cls.DEPLOYMENT, cls.STATION),
                                    events=tuple(e.format(pid=cls.robot.pid, cls=cls) for e in cls.EVENTS)).run()
        finally:
            if cls.robot.poll() is None:
                cls.robot.send_signal(signal.SIGTERM)
                cls.robot.wait(timeout=10)
            cls.robot_out.close()

    def slave_status(self):
        return self.run_.station_status("slave")

    def test_run_completed_on_the_wire(self):
        self.assertEqual(self.run_.returncode, 0, self.run_.describe())
        self.assertIn("driver plugin udp (", self.run_.log(self.STATION.split("_")[0]))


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
        self.assert_reset_to_idle_then_engaged(self.slave_status(), reset_mono, engage_mono)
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


class MasterDeviceOnTheWire(WireRun):
    NAME = "wire_master_device"
    ROBOT = "wam.yaml"
    DEPLOYMENT = "local_wam_wire.yaml"
    STATION = "master_station"
    EVENTS = (f"{DEVICE_KILL_S}=run:kill -KILL {{pid}}",)

    @classmethod
    def prepare(cls):
        trajectory = os.path.join(cls.folder, "device_trajectory.csv")
        # The device plays from its first greeting, on its own clock: long enough that a run whose
        # secured start stalled and began again (teleop-launch --start-attempts, 20 s each) still
        # records it moving.
        cls.trajectory = write_device_trajectory(trajectory, seconds=90.0)
        return ("--replay", trajectory)

    def kill_mono(self):
        return self.event_mono_ns(f"{DEVICE_KILL_S}=run:kill")

    def test_run_completed_on_the_wire(self):
        # The run lasts the scenario's duration (a device plays no script that ends), and ends ok
        # although the master's driver faulted: the stations stayed up and stopped cleanly.
        self.assertEqual(self.run_.returncode, 0, self.run_.describe())
        self.assertIn("driver plugin udp (", self.run_.log("master"))
        self.assertIn("libteleop_master_udp.so", self.run_.log("master"))

    def test_the_master_publishes_what_the_device_measures(self):
        master = self.run_.table("master_joint_state.csv", {"t_ns": lh.INT, **{f"q{j}": lh.FLOAT for j in range(1, 8)}})
        q = master.stack([f"q{j}" for j in range(1, 8)])
        self.assertGreater(len(q), 100, "hardly any master joint state: vacuous")
        distance = np.array([np.min(np.max(np.abs(self.trajectory - row), axis=1)) for row in q])
        self.assertLess(float(np.max(distance)), 1e-8, "a published master joint state is not a row of the device's")
        self.assertGreater(float(np.ptp(q[:, 0])), np.radians(3.0), "the device hardly moved: vacuous")

    def test_the_slave_follows_while_the_device_plays(self):
        self.assertIn("engaged", [state for _, state, _, _ in self.run_.station_status("mapper")])
        slave = self.run_.table("slave_joint_state.csv", {"t_ns": lh.INT, "arrival_mono_ns": lh.INT,
                                                         **{f"q{j}": lh.FLOAT for j in range(1, 7)}})
        q = slave.stack([f"q{j}" for j in range(1, 7)])
        before = np.asarray(slave["arrival_mono_ns"]) < self.kill_mono()
        self.assertGreater(float(np.max(np.abs(q[before] - q[0]))), 0.02, "the slave did not follow the device")

    def test_a_dead_device_faults_the_master_and_the_slave_holds(self):
        kill = self.kill_mono()
        faults = [(t, m) for t, _, _, m in self.run_.station_status("master") if "driver fault" in m]
        self.assertTrue(faults, f"the master never reported its driver fault\n{self.run_.describe()}")
        self.assertGreater(faults[0][0], kill, "a driver fault before the device was killed")
        self.assertLess((faults[0][0] - kill) * 1e-9, DETECT_S, f"reported {(faults[0][0] - kill) * 1e-9:.3f} s after")
        self.assertIn("stale measurement", faults[0][1])
        master = self.run_.table("master_joint_state.csv", {"t_ns": lh.INT, "arrival_mono_ns": lh.INT})
        late = np.asarray(master["arrival_mono_ns"]) > kill + DETECT_S * 1e9
        self.assertFalse(late.any(), f"{int(late.sum())} master joint states after the fault")
        slave = self.run_.table("slave_joint_state.csv", {"arrival_mono_ns": lh.INT,
                                                         **{f"q{j}": lh.FLOAT for j in range(1, 7)}})
        q = slave.stack([f"q{j}" for j in range(1, 7)])
        held = np.asarray(slave["arrival_mono_ns"]) > kill + SETTLE_S * 1e9
        self.assertGreater(int(held.sum()), 50, "the run ended before the hold could be judged: vacuous")
        motion = float(np.max(np.abs(q[held] - q[held][0])))
        self.assertLess(motion, HOLD_RAD, f"the slave moved {motion:.4f} rad after the master's device died")


if __name__ == "__main__":
    lh.unittest_main()
