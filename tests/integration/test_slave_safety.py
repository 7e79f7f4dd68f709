#!/usr/bin/python3
"""The slave follows the arm that is there (issue 20, items 4 and 5), run end to end: teleop-launch
starts the three stations as processes with a simulated Titan that starts away from the robot
file's initial pose (slave_station.sim_start_deg) and, in one run, jams its elbow (a stuck valve,
slave_station.sim_jam_joint); the tests judge the recording (docs/recordings.md).

    TELEOP_BIN_DIR=build/bin TELEOP_ITEST_DOMAIN=180 /usr/bin/python3 tests/integration/test_slave_safety.py DisplacedStart

Properties, each from the recording's times and joints:
- The slave warns at start-up of the one bound the displaced deployment sets loose on purpose.
- The slave's first joint state is the displaced start (not titan.yaml's initial_deg), and no
  joint moves (within the recording's 10 digits, START_STILL_RAD) until the first engaged command
  was published: the station never drives the arm to a pose of its own.
- No joint moves faster than its velocity limit over any window of >= 20 ms (x 1.05: a 1 ms stamp
  error in 20 ms, as the hostile tests), nor accelerates harder than its limit over windows of
  ACCEL_WINDOW_S (second differences of the joints interpolated at t, t + W, t + 2W): x 1.05 plus
  what a stamp error of STAMP_ERROR_S at the run's joint speed v makes of it, 4 v e / W^2.
- Jammed run (the elbow, q3, freezes 1 s after the arm first moves): the slave reports
  STATION_FAULT (state 'fault', hold_reason 'joint_divergence', the joint named in its message),
  never before the jam; from the fault + SETTLE_S on, until the RESET, no joint moves more than
  STOPPED_RAD (its set-point stops within v / a < 0.1 s, the sim arm's 30 ms lag settles within
  0.3 s); an ENGAGE while faulted leaves it faulted; the RESET makes it idle without moving the arm
  (the set-point is taken from the jammed arm, not driven back: motion <= RESEED_STILL_RAD until the
  next engage), and the next ENGAGE engages it again.
"""
import os
import sys
import unittest

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.realpath(__file__)))

import launch_harness as lh  # noqa: E402

HERE = os.path.dirname(os.path.realpath(__file__))
DATA = os.path.join(HERE, "data")
SOURCE_DIR = os.path.dirname(os.path.dirname(HERE))

SIM_START_DEG = [6, 41, -86, 49, 4, -5]        # tests/integration/data/local_slave_displaced.yaml
TITAN_INITIAL_DEG = [0, 45, -90, 45, 0, 0]     # config/robots/titan.yaml initial_deg
JAMMED_JOINT = 2                               # 0-based: q3, local_slave_jammed.yaml sim_jam_joint 3
JAM_AFTER_S = 1.0                              # local_slave_jammed.yaml sim_jam_after_s
START_STILL_RAD = 1e-9
VELOCITY_WINDOW_S = 0.02
VELOCITY_TOLERANCE = 1.05
ACCEL_WINDOW_S = 0.1
STAMP_ERROR_S = 0.002
SETTLE_S = 0.5
STOPPED_RAD = 1e-3
RESEED_STILL_RAD = 1e-6
# The scripted operator events of the jammed run, seconds after the launcher's engage. The fault
# comes some 3-4 s after the engage (0.5 s start delay, 1 s to the jam, then the elbow's set-point
# runs 0.05 rad from it at ~0.05-0.15 rad/s, plus 0.25 s).
ENGAGE_WHILE_FAULTED_S = 6.5
RESET_S = 7.0
ENGAGE_AGAIN_S = 7.5


def robot_limits(robot_file):
    """velocity_max_deg_s and acceleration_max_deg_s2 of every joint of a robot file, in rad/s and
    rad/s^2 (read with the YAML parser: the same numbers the slave's config loader reads)."""
    import yaml
    with open(robot_file, encoding="utf-8") as f:
        joints = yaml.safe_load(f)["joints"]
    return (np.radians([j["velocity_max_deg_s"] for j in joints]),
            np.radians([j["acceleration_max_deg_s2"] for j in joints]))


class SlaveSafetyRun(lh.RunAssertions, unittest.TestCase):
    """Runs the demo once on the class's deployment; the test methods judge the recording."""

    NAME = None
    DEPLOYMENT = None
    EVENTS = ()
    EXTRA_ARGS = ()

    @classmethod
    def setUpClass(cls):
        if cls.NAME is None:
            raise unittest.SkipTest("base class")
        cls.run_ = lh.LaunchRun(cls.NAME, "config/scenarios/demo.yaml", lh.test_domain_id(), events=cls.EVENTS,
                                deployment=os.path.join(DATA, cls.DEPLOYMENT), extra_args=cls.EXTRA_ARGS).run()
        joints = cls.run_.table("slave_joint_state.csv", {"t_ns": lh.INT, **{f"q{j}": lh.FLOAT for j in range(1, 7)}})
        order = np.argsort(joints["t_ns"], kind="stable")
        cls.t_ns = joints["t_ns"][order]
        cls.q = joints.stack([f"q{j}" for j in range(1, 7)])[order]
        cls.v_max, cls.a_max = robot_limits(os.path.join(SOURCE_DIR, "config", "robots", "titan.yaml"))

    # --- helpers
    def info(self):
        return self.run_.describe()

    def slave_status(self):
        status = self.run_.table("status.csv", {"t_ns": lh.INT, "station": lh.STR, "state": lh.STR,
                                                "hold_reason": lh.STR, "message": lh.STR}, allow_nonfinite=True)
        rows = [(int(t), s, r, m) for t, n, s, r, m in zip(status["t_ns"], status["station"], status["state"],
                                                           status["hold_reason"], status["message"]) if n == "slave"]
        return sorted(rows)

    def first_engaged_command_ns(self):
        commands = self.run_.commands()
        engaged = np.asarray(commands["engaged"], dtype=bool)
        self.assertTrue(engaged.any(), f"no engaged command\n{self.info()}")
        return int(np.min(commands["t_ns"][engaged]))

    def first_motion_ns(self):
        moved = np.nonzero(np.abs(self.q - self.q[0]).max(axis=1) > START_STILL_RAD)[0]
        self.assertTrue(len(moved), "the slave never moved: the test would be vacuous")
        return int(self.t_ns[moved[0]])

    def joints_at(self, t_ns):
        t = (self.t_ns - self.t_ns[0]) * 1e-9
        s = (np.asarray(t_ns, dtype=np.int64) - self.t_ns[0]) * 1e-9
        return np.array([np.interp(s, t, self.q[:, j]) for j in range(6)]).T

    def motion_between(self, from_ns, to_ns):
        inside = (self.t_ns >= from_ns) & (self.t_ns <= to_ns)
        self.assertGreater(int(np.sum(inside)), 10, "too few slave samples in the interval")
        q = self.q[inside]
        return np.abs(q - q[0]).max(axis=0)

    def check_velocity_and_acceleration(self, joints):
        t = (self.t_ns - self.t_ns[0]) * 1e-9
        # Velocity over every window of >= 20 ms between samples.
        worst_v = 0.0
        for lag in range(1, 40):
            dt = t[lag:] - t[:-lag]
            ok = dt >= VELOCITY_WINDOW_S
            if not ok.any():
                continue
            speed = np.abs(self.q[lag:] - self.q[:-lag])[ok][:, joints] / dt[ok][:, None]
            worst_v = max(worst_v, float(np.max(speed / self.v_max[joints])))
        self.assertLessEqual(worst_v, VELOCITY_TOLERANCE, "joint velocity over its limit")
        # Acceleration: second differences over W, every 5 ms.
        w = ACCEL_WINDOW_S
        s = np.arange(t[0], t[-1] - 2 * w, 0.005)
        q0 = self.joints_at(self.t_ns[0] + (s * 1e9).astype(np.int64))
        q1 = self.joints_at(self.t_ns[0] + ((s + w) * 1e9).astype(np.int64))
        q2 = self.joints_at(self.t_ns[0] + ((s + 2 * w) * 1e9).astype(np.int64))
        accel = np.abs(q2 - 2 * q1 + q0) / w ** 2
        speed = np.maximum(np.abs(q1 - q0), np.abs(q2 - q1)) / w
        allowed = VELOCITY_TOLERANCE * self.a_max + 4 * speed * STAMP_ERROR_S / w ** 2
        ratio = accel[:, joints] / allowed[:, joints]
        worst = float(np.max(ratio))
        where = np.unravel_index(int(np.argmax(ratio)), ratio.shape)
        print(f"note: joint velocity <= {worst_v:.2f} x its limit; acceleration <= {worst:.2f} x its bound "
              f"(q{joints[where[1]] + 1} at {s[where[0]]:.2f} s: {accel[where[0], joints[where[1]]]:.2f} rad/s^2)",
              file=sys.stderr)
        self.assertLessEqual(worst, 1.0, "joint acceleration over its limit")

    # --- checks of every run
    def test_run_completed(self):
        self.assertFalse(self.run_.timed_out, self.info())
        self.assertEqual(self.run_.returncode, 0, self.info())
        self.assertEqual(self.run_.run_json()["result"], "ok", self.info())
        self.assertEqual(self.run_.leftover, [], "processes of this run still alive after the launcher ended")

    def test_starts_at_the_arm_not_at_the_robot_files_pose(self):
        np.testing.assert_allclose(self.q[0], np.radians(SIM_START_DEG), atol=1e-9)
        self.assertGreater(float(np.max(np.abs(self.q[0] - np.radians(TITAN_INITIAL_DEG)))), 0.05)
        log = self.run_.log("slave")
        self.assertIn("set-point starts at the measured joints [6, 41, -86, 49, 4, -5] deg", log)

    def test_never_moves_before_the_first_engaged_command(self):
        first_ns = self.first_engaged_command_ns()
        before = self.t_ns < first_ns
        # The recorder hears the slave from its first samples on; how many come before the mapper's
        # first engaged command depends on the discovery and the machine's load (8-100 seen).
        self.assertGreaterEqual(int(np.sum(before)), 5, f"too few slave samples before the engage\n{self.info()}")
        moved = float(np.max(np.abs(self.q[before] - self.q[0])))
        self.assertLessEqual(moved, START_STILL_RAD, "the slave moved before it was commanded")


class DisplacedStart(SlaveSafetyRun):
    """The demo from a displaced start: followed from where the arm is, with no fault (the default
    divergence bound is not too tight for the sim arm's lag) and within the joint limits."""

    NAME = "slave_safety_displaced"
    DEPLOYMENT = "local_slave_displaced.yaml"
    # The operator engages 1 s after the stations are ready, so that the recorder surely has the
    # slave's samples from before the engage (engaged at once, a loaded machine once left it 1).
    EXTRA_ARGS = ("--no-engage",)
    EVENTS = ("1=engage",)

    def test_follows_without_a_fault(self):
        states = {state for _, state, _, _ in self.slave_status()}
        self.assertIn("engaged", states, self.info())
        self.assertNotIn("fault", states, [r for r in self.slave_status() if r[1] == "fault"][:3])
        # It did follow the box (the mapper anchored at the displaced EE): the arm moved.
        self.assertGreater(float(np.max(np.abs(self.q - self.q[0]))), 0.05)

    def test_velocity_and_acceleration_within_the_limits(self):
        self.check_velocity_and_acceleration(list(range(6)))

    def test_warns_of_a_loose_bound(self):
        # local_slave_displaced.yaml sets max_tracking_error_m 0.11 (2.2x its default 0.05).
        warnings = [line for line in self.run_.log("slave").splitlines() if "looser than its default" in line]
        self.assertEqual(len(warnings), 1, warnings)
        self.assertIn("[warning]", warnings[0])
        self.assertIn("slave_station.max_tracking_error_m = 0.11 m is 2.2x looser than its default 0.05 m", warnings[0])


class JammedJoint(SlaveSafetyRun):
    """The elbow jams mid-run: the station faults, stops, refuses to engage until RESET, and after
    the RESET starts from where the arm is."""

    NAME = "slave_safety_jammed"
    DEPLOYMENT = "local_slave_jammed.yaml"
    EVENTS = (f"{ENGAGE_WHILE_FAULTED_S}=engage", f"{RESET_S}=reset", f"{ENGAGE_AGAIN_S}=engage")

    def fault_ns(self):
        faults = [(t, reason, message) for t, state, reason, message in self.slave_status() if state == "fault"]
        self.assertTrue(faults, f"the slave never reported a fault\n{self.info()}")
        return faults[0]

    def test_jammed_joint_faults_the_station(self):
        t_ns, reason, message = self.fault_ns()
        self.assertEqual(reason, "joint_divergence")
        self.assertIn("elbow_pitch", message)
        jam_ns = self.first_motion_ns() + int(JAM_AFTER_S * 1e9)
        self.assertGreater(t_ns, jam_ns - int(0.05e9), "a fault before the joint jammed")
        self.assertLess(t_ns, self.event_ns(f"{ENGAGE_WHILE_FAULTED_S}=engage"),
                        "no fault before the scripted engage: the run's timing does not test what it says")
        self.assertIn("FAULT (joint_divergence: elbow_pitch", self.run_.log("slave"))

    def test_fault_stops_the_arm_until_reset(self):
        t_ns, _, _ = self.fault_ns()
        moved = self.motion_between(t_ns + int(SETTLE_S * 1e9), self.event_ns(f"{RESET_S}=reset"))
        self.assertLessEqual(float(np.max(moved)), STOPPED_RAD, f"joints moved {moved} while faulted")

    def test_engage_does_not_clear_the_fault(self):
        fault_ns, _, _ = self.fault_ns()
        engage_ns = self.event_ns(f"{ENGAGE_WHILE_FAULTED_S}=engage")
        reset_ns = self.event_ns(f"{RESET_S}=reset")
        between = [state for t, state, _, _ in self.slave_status() if fault_ns <= t < reset_ns]
        after_engage = [state for t, state, _, _ in self.slave_status() if engage_ns + int(0.1e9) <= t < reset_ns]
        self.assertTrue(after_engage, "no slave status between the engage and the reset: vacuous")
        self.assertEqual(set(between), {"fault"}, "the fault cleared without a RESET")

    def test_reset_starts_from_the_arm_and_engages_again(self):
        reset_ns = self.event_ns(f"{RESET_S}=reset")
        engage_ns = self.event_ns(f"{ENGAGE_AGAIN_S}=engage")
        self.assert_reset_to_idle_then_engaged(self.slave_status(), reset_ns, engage_ns)
        # Between the RESET and the next ENGAGE nothing moves: the set-point was taken from the
        # jammed arm, not driven back to where it was commanded before the fault.
        moved = self.motion_between(reset_ns, engage_ns)
        self.assertLessEqual(float(np.max(moved)), RESEED_STILL_RAD, f"joints moved {moved} after the reset")

    def test_velocity_and_acceleration_within_the_limits(self):
        # The jammed joint itself stops at once when it jams: that is the fault, not a command.
        self.check_velocity_and_acceleration([j for j in range(6) if j != JAMMED_JOINT])


if __name__ == "__main__":
    lh.unittest_main()
