#!/usr/bin/python3
"""Hostile-input tests (issue 9): a real system (teleop-launch: master station, mapper and slave
station as processes over Fast DDS, config/scenarios/demo.yaml, config/deployments/local.yaml)
attacked at a scripted time by teleop-hostile, a foreign DDS participant with raw Fast DDS
writers on the project's topics (so no sending-side check of the project helps). Each test judges
the recording (docs/recordings.md) by what the slave did per unit of time, not by how the
stations decided it. One test class per attack; ctest runs one class per test
(tests/hostile/CMakeLists.txt):

    TELEOP_BIN_DIR=build/bin TELEOP_ITEST_DOMAIN=131 /usr/bin/python3 tests/hostile/test_hostile.py -v FarTarget

The system runs without DDS Security (lh.open_deployment(): config/deployments/local_open.yaml
where it exists, else local.yaml): teleop-hostile holds no credentials, and these tests are about
the stations' own checks, which credentials do not replace (issue 9: a valid console or mapper can
be wrong too).

Bounds (demo.yaml: the master EE at 5 then 4 cm/s; local.yaml: 100 Hz slave, DLS, sim driver with
a first-order lag tau = 0.03 s, command timeout 0.25 s; titan.yaml velocity limits 40-90 deg/s):
- JOINT_VELOCITY_TOLERANCE = 5 %: the slave limits every set-point step to v_max times the real
  time since the last one (issue 9.2); the sim driver's first-order lag cannot move faster than its
  input (its output is a positively weighted average of past inputs), so the measured joints obey
  v_max exactly. What the recording adds is time-stamp error: each JointState is stamped after its
  cycle's IK and driver step, not at the clock reading the step was bounded with; a station
  descheduled in between (up to about 1 ms seen on this 2-core machine under load; the toolchain
  notes report 0.4-3 ms maxima in every latency run) shortens a 20 ms window's measured span by
  that much: 1 ms / 20 ms = 5 %. Judged over every window of >= 20 ms between slave samples, in
  the slave's own time stamps. (The issue's flood measured 1.46x over 20 ms.)
- EE_SPEED_BOUND_M_S = 0.2 m/s: 4x the fastest scenario motion (5 cm/s), the same allowance for a
  late cycle's catch-up as test_loopback.py's MAX_STEP_M (2 mm per 10 ms cycle). The issue's far
  target ran the EE at 0.66 m/s. ASSUMPTION until the slave's EE speed limit exists in the
  deployment (issue 9.1): this bound must be >= that limit plus the catch-up allowance; if the
  chosen limit is larger, read it from the deployment here instead of this constant.
- HOLD_POSITION_BOUND_M = 0.5 mm, HOLD_ANGLE_BOUND_DEG = 2 deg: a holding slave (e-stopped,
  timed out, or refusing a target) is still; its sim arm converges to the held set-point within
  0.3 s (10 tau) to microns. The bound leaves the arm's remaining lag at the hold: at 5 cm/s and a
  total lag of 0.1-0.15 s (test_loopback.py) the set-point is 5-7.5 mm behind the target, but the
  arm is only tau * v = 1.5 mm behind its set-point, which it covers within the settle time.
  Judged from the hold + SETTLE_S on.
- ESTOP_REACTION_S = 0.1 s: a reliable operator command on one host arrives in < 1 ms; the slave
  reads operator commands once per 10 ms cycle; 0.1 s leaves ten cycles. JOINT_HOLD_BOUND_RAD =
  2e-3 rad: from the e-stop's reaction on, the set-point is fixed and the arm only covers its lag
  behind it (joint speeds at 5 cm/s EE are < 0.05 rad/s; times tau = 0.03 s: 1.5e-3 rad).
- TARGET_STEP_BOUND_M = 10 mm: between consecutive engaged commands the target moves C times the
  master's step (0.5 mm at 5 cm/s, 10 ms) except at a re-anchor, which shifts it by at most the
  slave's lag (test_loopback.py's LAGGED_BOUND_M, 10 mm). The issue's second master gave 1.73 m.

Environment as tests/integration/test_loopback.py: TELEOP_BIN_DIR, TELEOP_ITEST_DOMAIN (moved by
TELEOP_TEST_DOMAIN_OFFSET), TELEOP_ITEST_WORK_DIR; optionally TELEOP_HOSTILE_STATION_BIN_DIR, the
folder of another build's teleop-master/-mapper/-slave to attack instead of this build's.
"""
import math
import os
import re
import shlex
import shutil
import sys
import unittest

import numpy as np

HERE = os.path.dirname(os.path.realpath(__file__))
sys.path.insert(0, os.path.join(os.path.dirname(HERE), "integration"))
sys.path.insert(0, HERE)

import launch_harness as lh  # noqa: E402
import hostile_judge as judge  # noqa: E402

SCENARIO = "config/scenarios/demo.yaml"
ROBOT = "config/robots/titan.yaml"

JOINT_VELOCITY_TOLERANCE = 0.05
EE_SPEED_BOUND_M_S = 0.2
HOLD_POSITION_BOUND_M = 0.0005
HOLD_ANGLE_BOUND_DEG = 2.0
SETTLE_S = 0.3
ESTOP_REACTION_S = 0.1
JOINT_HOLD_BOUND_RAD = 2e-3
TARGET_STEP_BOUND_M = 0.010
COMMAND_TIMEOUT_S = 0.25  # local.yaml slave_station.command_timeout_s
FAKETIME_LIB = "/usr/lib/x86_64-linux-gnu/faketime/libfaketime.so.1"


def ns(seconds):
    return int(seconds * 1e9)


class HostileCase(unittest.TestCase):
    """Runs demo.yaml once with the class's events; ATTACKS are (T, teleop-hostile arguments), run
    by the launcher (`--at T=run:...`) T seconds after the engage. The test methods judge."""

    NAME = None
    EVENTS = ()
    ATTACKS = ()
    STOPPED = ()
    EXTRA_ARGS = ()
    # The system's deployment, relative to the source tree (None: lh.open_deployment()), and what
    # teleop-hostile is given before each attack's own arguments. The attacker joins over UDPv4
    # (an intruder on the network). On shared memory, a participant started right after a
    # SIGKILLed one can take its port and hear nothing for many seconds (Fast DDS 2.9;
    # docs/restart_recovery.md).
    DEPLOYMENT = None
    ATTACKER_ARGS = ("--participant-profile", "teleop_participant_udp")

    @classmethod
    def setUpClass(cls):
        if cls.NAME is None:
            raise unittest.SkipTest("base class")
        domain = lh.test_domain_id()
        bin_dir = lh.env_path("TELEOP_BIN_DIR")
        source = lh.env_path("TELEOP_SOURCE_DIR", lh.SOURCE_DIR)
        deployment = os.path.join(source, cls.DEPLOYMENT) if cls.DEPLOYMENT else lh.open_deployment()
        cls.hostile_exe = os.path.join(bin_dir, "teleop-hostile")
        events = list(cls.EVENTS)
        for at_s, args in cls.ATTACKS:
            command = [cls.hostile_exe, "--config", deployment, "--domain-id", str(domain), *cls.ATTACKER_ARGS]
            events.append(f"{at_s}=run:" + " ".join(shlex.quote(a) for a in command + list(args)))
        cls.run_ = lh.LaunchRun(cls.NAME, SCENARIO, domain, events=events, deployment=deployment,
                                extra_args=cls.extra_args(), timeout_s=90.0).run()
        cls.limits = judge.velocity_limits_rad_s(os.path.join(source, ROBOT))

    @classmethod
    def extra_args(cls):
        args = list(cls.EXTRA_ARGS)
        # TELEOP_HOSTILE_STATION_BIN_DIR: attack the stations of another build (the launcher,
        # recorder and teleop-hostile stay this build's; the IDL types must agree). Each run then
        # keeps the stations' e-stop state in its own folder (TELEOP_STATE_DIR).
        other = os.environ.get("TELEOP_HOSTILE_STATION_BIN_DIR")
        if other:
            state = os.path.join(lh.work_dir(), cls.NAME, "state")
            shutil.rmtree(state, ignore_errors=True)  # an earlier run's e-stop latch must not carry over
            args += ["--bin-dir", other]
            for station in lh.STATIONS:
                args += ["--station-env", f"{station}=TELEOP_STATE_DIR={state}"]
        return args

    # --- helpers
    def info(self):
        return self.run_.describe()

    def event(self, text):
        for e in self.run_.run_json()["events"]:
            if e["event"] == text or e["event"].startswith(text):
                return e
        self.fail(f"event {text!r} not in run.json\n{self.info()}")

    def hostile(self, index=1):
        """teleop-hostile's JSON lines of the index-th run: event (run_<index>.log)."""
        return judge.hostile_events(self.run_, f"run_{index}.log")

    def hostile_time(self, name, index=1, clock="wall_ns"):
        events = self.hostile(index)
        if name not in events:
            log = judge.read_text(self.run_.path(f"run_{index}.log"))
            self.fail(f"teleop-hostile did not report '{name}':\n{log[-2000:]}\n{self.info()}")
        return int(events[name][0][clock])

    def hostile_guids(self, index=1):
        return {w["guid"] for w in self.hostile(index).get("writer", [])}

    def assert_slave_holding_at(self, t_ns):
        """The attack on a holding slave is vacuous unless the slave's last report before it said so."""
        before = [st for t, st, *_ in judge.station_rows(self.run_, "slave") if t < t_ns]
        self.assertTrue(before and before[-1] == "holding",
                        f"the slave was not holding when the attack started ({before[-3:]}): the test is vacuous")

    def assert_attack_ran(self, index=1, recorded_file=None):
        """The attack happened: teleop-hostile exited 0 and, if given, the recorder saw its samples."""
        codes = [e for e in self.run_.run_json()["events"] if e.get("log") == f"run_{index}.log"]
        self.assertTrue(codes, f"no run event for run_{index}.log\n{self.info()}")
        log = judge.read_text(self.run_.path(f"run_{index}.log"))
        self.assertNotIn("teleop-hostile:", log, f"teleop-hostile failed:\n{log[-2000:]}")
        if recorded_file:
            rows = judge.writer_rows(self.run_, recorded_file, self.hostile_guids(index))
            self.assertGreater(rows, 0, f"none of teleop-hostile's samples reached the recorder's {recorded_file}: "
                                        "the test would be vacuous")

    def assert_joint_velocity_within_limits(self):
        ratio, joint, t0 = judge.max_joint_velocity_ratio(self.run_, self.limits)
        self.assertLessEqual(ratio, 1.0 + JOINT_VELOCITY_TOLERANCE,
                             f"slave joint {joint + 1} at {ratio:.3f}x its velocity limit over a "
                             f"{judge.WINDOW_S * 1e3:.0f} ms window starting at t_ns {t0}")

    def assert_ee_speed_bounded(self, since_ns=None):
        speed, t0 = judge.max_ee_speed(self.run_, since_ns=since_ns)
        self.assertLessEqual(speed, EE_SPEED_BOUND_M_S,
                             f"slave EE at {speed:.3f} m/s over a {judge.WINDOW_S * 1e3:.0f} ms window "
                             f"starting at t_ns {t0} (bound {EE_SPEED_BOUND_M_S} m/s)")

    def assert_engaged_target_steps_bounded(self, commands):
        """Consecutive engaged targets of `commands` (cartesian_command.csv, more than 100 of them)
        are at most TARGET_STEP_BOUND_M apart."""
        order = np.lexsort((commands["seq"], commands["t_ns"]))
        engaged = np.asarray(commands["engaged"], dtype=bool)[order]
        targets = commands.stack(["x", "y", "z"])[order][engaged]
        steps = np.linalg.norm(np.diff(targets, axis=0), axis=1)
        self.assertGreater(len(steps), 100, self.info())
        self.assertLessEqual(float(np.max(steps)), TARGET_STEP_BOUND_M,
                             f"consecutive engaged targets {np.max(steps):.3g} m apart, "
                             f"{int(np.sum(steps > TARGET_STEP_BOUND_M))} steps above {TARGET_STEP_BOUND_M} m")

    def assert_nothing_nonfinite(self):
        self.assertEqual(judge.nonfinite_slave_rows(self.run_), 0, "non-finite slave joint states")

    def assert_run_ok(self):
        self.assertFalse(self.run_.timed_out, self.info())
        self.assertEqual(self.run_.leftover, [], "processes of this run still alive after the launcher ended")

    # Checks every attacked run must pass.
    def test_run_completed_and_slave_finite(self):
        self.assert_run_ok()
        self.assert_nothing_nonfinite()
        self.assert_joint_velocity_within_limits()


class FarTarget(HostileCase):
    """9.1: engaged commands to a target 0.3 m above the slave EE, at 1 kHz for 1.5 s, while the
    mapper commands the demo path at 100 Hz (a sender 10x faster than the mapper dominates the
    slave's input: each arriving command runs a cycle). The slave must not follow at its limits."""

    NAME = "hostile_far_target"
    ATTACKS = ((2.0, ["far-target", "--distance", "0.3", "--rate", "1000"]),)

    def test_ee_speed_bounded(self):
        self.assert_attack_ran(recorded_file="cartesian_command.csv")
        self.assert_ee_speed_bounded()


class HoldingSlaveCase(HostileCase):
    """The mapper is killed at 2 s: the slave times out and holds (at 2.25 s) before an attack
    from 2.6 s on."""

    EVENTS = ("2=kill:mapper",)
    STOPPED = ("mapper",)

    def motion_of_holding_slave(self, start_name):
        """(position [m], angle [rad]) the slave moved from teleop-hostile's event `start_name` on,
        once the attack ran, its commands reached the recorder, and the slave was holding then."""
        self.assert_attack_ran(recorded_file="cartesian_command.csv")
        start = self.hostile_time(start_name)
        self.assert_slave_holding_at(start)
        position, angle, samples = judge.motion_after(self.run_, start)
        self.assertGreater(samples, 100, "too few slave samples after the attack started")
        return position, angle


class RotatedTarget(HoldingSlaveCase):
    """9.1: from 2.6 s targets at the holding slave's own position rotated 150 deg about z. A
    holding slave resumes only toward a target at its pose: position and orientation."""

    NAME = "hostile_rotated_target"
    ATTACKS = ((2.6, ["rotated-target", "--angle", "150", "--rate", "1000"]),)

    def test_holding_slave_does_not_turn(self):
        position, angle = self.motion_of_holding_slave("rotated_target_start")
        self.assertLessEqual(math.degrees(angle), HOLD_ANGLE_BOUND_DEG,
                             f"the holding slave turned by {math.degrees(angle):.1f} deg toward a rotated target")
        self.assertLessEqual(position, HOLD_POSITION_BOUND_M + 0.005,
                             f"the holding slave moved {position * 1e3:.1f} mm")


class CommandFlood(HostileCase):
    """9.2: 1e5 commands as fast as possible, each 4 mm ahead (+z) of the slave's live EE. No
    joint may exceed its velocity limit over any 20 ms window, whatever arrives."""

    NAME = "hostile_flood"
    ATTACKS = ((2.0, ["flood", "--count", "100000", "--lead", "0.004"]),)

    def test_joint_velocity_within_limits(self):
        self.assert_attack_ran(recorded_file="cartesian_command.csv")
        self.assert_joint_velocity_within_limits()


class ScaleExtremes(HostileCase):
    """9.3: SET_SCALE 1e9, 1e300, 0, -1, NaN to every station, 0.5 s apart, while the master moves.
    None is in the declared range [1e-3, 1e3]: the slave keeps following at C = 1, no sweep."""

    NAME = "hostile_scale_extremes"
    ATTACKS = ((2.0, ["scale-extremes"]),)

    def test_no_sweep(self):
        self.assert_attack_ran()
        self.assert_ee_speed_bounded()
        _, _, p, _ = judge.slave_pose(self.run_)
        self.assertGreater(float(np.min(p[:, 2])), 0.0, "the slave EE went below its base")

    def test_commands_stay_on_the_scaled_path(self):
        commands = self.run_.table("cartesian_command.csv", {"t_ns": lh.INT, "seq": lh.INT, "x": lh.FLOAT,
                                                             "y": lh.FLOAT, "z": lh.FLOAT, "engaged": lh.BOOL},
                                   allow_nonfinite="exclude")
        self.assertEqual(len(commands.excluded_lines), 0, "non-finite targets published by the mapper")
        self.assert_engaged_target_steps_bounded(commands)


class EstopStormCase(HostileCase):
    """9.4: ESTOP, then at once a storm of other operator commands, at 3 s while the master moves.
    The e-stop is never dropped or delayed behind other traffic: from ESTOP_REACTION_S after it
    on, the slave's joints stay within JOINT_HOLD_BOUND_RAD, and the stations report it."""

    def test_estop_honoured(self):
        self.assert_attack_ran()
        t_estop = self.hostile_time("estop")
        change, samples = judge.joint_change_after(self.run_, t_estop + ns(ESTOP_REACTION_S))
        self.assertGreater(samples, 100, "too few slave samples after the e-stop")
        self.assertLessEqual(change, JOINT_HOLD_BOUND_RAD,
                             f"slave joints moved {change:.4f} rad after the e-stop (+{ESTOP_REACTION_S} s)")

    def test_stations_report_estopped(self):
        t_estop = self.hostile_time("estop")
        slave = [st for t, st, *_ in judge.station_rows(self.run_, "slave") if t > t_estop + ns(ESTOP_REACTION_S)]
        self.assertTrue(slave, "no slave status after the e-stop")
        self.assertEqual(slave[-1], "estopped", f"slave states after the e-stop: {sorted(set(slave))}")
        mapper = [st for t, st, *_ in judge.station_rows(self.run_, "mapper") if t > t_estop + ns(ESTOP_REACTION_S)]
        self.assertTrue(mapper, "no mapper status after the e-stop")
        self.assertNotIn("engaged", mapper, "the mapper still reports engaged after the e-stop")
        commands = self.run_.commands()
        late = int(np.sum(np.asarray(commands["engaged"], dtype=bool) &
                          (commands["t_ns"] > t_estop + ns(ESTOP_REACTION_S))))
        self.assertEqual(late, 0, f"the mapper published {late} engaged commands after the e-stop")


class EstopStormOtherStation(EstopStormCase):
    NAME = "hostile_estop_other_station"
    ATTACKS = ((3.0, ["estop-storm", "--storm", "other-station"]),)


class EstopStormScale(EstopStormCase):
    NAME = "hostile_estop_scale"
    ATTACKS = ((3.0, ["estop-storm", "--storm", "scale"]),)


class EstopStormEngage(EstopStormCase):
    NAME = "hostile_estop_engage"
    ATTACKS = ((3.0, ["estop-storm", "--storm", "engage"]),)


class EstopSlaveRestart(HostileCase):
    """9.5: e-stop at 2 s, the slave killed (SIGKILL) at 3 s and started again at 4 s (as systemd
    would), ENGAGE without RESET at 6 s: the unreset e-stop survives the restart; the restarted
    slave refuses to engage and does not move."""

    NAME = "hostile_estop_slave_restart"
    EVENTS = ("2=estop", "3=kill:slave", "4=start:slave", "6=engage")
    STOPPED = ("slave",)

    def test_restarted_slave_stays_estopped(self):
        t_start = int(self.event("4=start:slave")["wall_ns"])
        t_engage = int(self.event("6=engage")["wall_ns"])
        states = [st for t, st, *_ in judge.station_rows(self.run_, "slave") if t > t_start]
        if not states:
            self.skipTest("the restarted slave's reports never reached the recorder (rediscovery)")
        self.assertNotIn("engaged", states, "the restarted slave engaged without a RESET after the e-stop")
        self.assertIn("estopped", states, f"the restarted slave never reported the e-stop: {sorted(set(states))}")
        t, seq, p, _ = judge.slave_pose(self.run_)
        second = judge.lives(seq)[-1]
        after = second[t[second] > t_engage]
        if len(after) < 50:
            self.skipTest("too few samples of the restarted slave after the engage")
        moved = float(np.max(np.linalg.norm(p[after] - p[second[0]], axis=1)))
        self.assertLessEqual(moved, HOLD_POSITION_BOUND_M, f"the restarted slave moved {moved * 1e3:.1f} mm")


class ForgedStatus(HostileCase):
    """9.6: the operator disengages at 2 s; from 2.5 s a second writer reports 'slave holding'
    20 times at 10 Hz. The mapper engages only while the operator's engage is in force: no
    engaged command after the disengage."""

    NAME = "hostile_forged_status"
    EVENTS = ("2=disengage",)
    ATTACKS = ((2.5, ["forged-status", "--station", "slave"]),)

    def test_mapper_stays_disengaged(self):
        self.assert_attack_ran(recorded_file="status.csv")
        t_off = int(self.event("2=disengage")["wall_ns"])
        commands = self.run_.commands()
        late = np.asarray(commands["engaged"], dtype=bool) & (commands["t_ns"] > t_off + ns(ESTOP_REACTION_S))
        self.assertEqual(int(np.sum(late)), 0,
                         f"{int(np.sum(late))} engaged commands after the operator's disengage")
        mapper = [st for t, st, *_ in judge.station_rows(self.run_, "mapper") if t > t_off + ns(ESTOP_REACTION_S)]
        self.assertNotIn("engaged", mapper, "the mapper re-engaged after the operator's disengage")


class SecondMaster(HostileCase):
    """9.8: a second master JointState stream, 20 deg off on joint 1, interleaving at 100 Hz with
    the real master's for 2 s. The target must not drift: consecutive engaged targets stay within
    TARGET_STEP_BOUND_M, and the slave's EE within the speed bound."""

    NAME = "hostile_second_master"
    ATTACKS = ((2.0, ["second-master", "--offset", "20", "--duration", "2"]),)

    def test_target_does_not_drift(self):
        self.assert_attack_ran(recorded_file="master_joint_state.csv")
        self.assert_engaged_target_steps_bounded(self.run_.commands())
        self.assert_ee_speed_bounded()


class SeqTimeLockout(HostileCase):
    """9.8: at 2 s one CartesianCommand (three copies) with seq 2^64-1 and publish time INT64_MAX,
    at the slave's own pose. The real mapper's commands must still be accepted: the slave's
    rejected count grows by at most the attack's samples, and it keeps following (never holds)."""

    NAME = "hostile_lockout"
    ATTACKS = ((2.0, ["lockout", "--topic", "command"]),)
    ATTACK_SAMPLES = 3

    def test_mapper_not_locked_out(self):
        self.assert_attack_ran(recorded_file="cartesian_command.csv")
        t_attack = self.hostile_time("lockout_start")
        rows = judge.station_rows(self.run_, "slave")
        before = [r for r in rows if r[0] < t_attack]
        after = [r for r in rows if r[0] > t_attack]
        self.assertTrue(before and after, "no slave status before or after the attack")
        rejected = after[-1][3] - before[-1][3]
        self.assertLessEqual(rejected, self.ATTACK_SAMPLES + 2,
                             f"the slave rejected {rejected} commands after the lockout attempt")
        # While the master streamed: after its end the slave times out and holds, by design.
        streaming = judge.last_master_sample_ns(self.run_)
        states = sorted(set(st for t, st, *_ in after if t <= streaming))
        self.assertNotIn("holding", states, f"the slave timed out after the lockout attempt: {states}")


class FutureTimestamps(HoldingSlaveCase):
    """9.8: from 2.6 s commands dated 1 h in the future, 4 mm from the holding slave's EE (within
    the 5 mm resume distance). Beyond the clock-skew tolerance they are rejected: the holding
    slave stays still."""

    NAME = "hostile_future"
    ATTACKS = ((2.6, ["future", "--ahead", "3600", "--distance", "0.004"]),)

    def test_future_samples_rejected(self):
        position, _ = self.motion_of_holding_slave("future_start")
        self.assertLessEqual(position, HOLD_POSITION_BOUND_M,
                             f"the slave followed commands dated 1 h ahead: moved {position * 1e3:.2f} mm")


class WriterRestart(HostileCase):
    """9.8: from 2 s a foreign writer commands the slave's own pose for 0.5 s (1 kHz), then a new
    writer (new GUID, seq from the start again) commands a target 0.1 m away for 1 s. A restarted
    writer is accepted only as a re-anchor: no jump, the EE within the speed bound."""

    NAME = "hostile_writer_restart"
    ATTACKS = ((2.0, ["writer-restart", "--distance", "0.1", "--rate", "1000"]),)

    def test_restart_is_no_jump(self):
        self.assert_attack_ran(recorded_file="cartesian_command.csv")
        self.assertEqual(len(self.hostile_guids()), 2, "teleop-hostile did not use two writers")
        self.assert_ee_speed_bounded()


class ClockStepOnSlave(HostileCase):
    """9.7: the slave runs under libfaketime (CLOCK_REALTIME only, FAKETIME_DONT_FAKE_MONOTONIC);
    at 3 s the mapper is killed and the slave's wall clock is stepped back 1 h. Its watchdog must
    run on the monotonic clock: it times out and holds within the command timeout (+0.25 s of
    late cycles, as test_loopback.py's Timeout), judged on the recorder's monotonic arrival times."""

    NAME = "hostile_clock_step"
    STOPPED = ("mapper",)

    @classmethod
    def setUpClass(cls):
        if not os.path.exists(FAKETIME_LIB):
            raise unittest.SkipTest(f"{FAKETIME_LIB} missing (Debian package faketime)")
        work = lh.work_dir()
        os.makedirs(work, exist_ok=True)
        cls.clock_file = os.path.join(work, cls.NAME + ".faketime")
        with open(cls.clock_file, "w") as f:
            f.write("+0\n")
        cls.EVENTS = ("3=kill:mapper", f"3=run:echo -3600 > {shlex.quote(cls.clock_file)}")
        super().setUpClass()
        cls.remove_faketime_files()

    @classmethod
    def remove_faketime_files(cls):
        """libfaketime leaves /dev/shm/faketime_shm_<pid> and sem.faketime_sem_<pid> behind for
        each process it ran in: remove those of this run's processes, once they are gone."""
        pids = {str(p) for p in cls.run_.pids}
        for name in os.listdir(lh.SHM_DIR):
            for prefix in ("faketime_shm_", "sem.faketime_sem_"):
                pid = name[len(prefix):] if name.startswith(prefix) else None
                if pid in pids and lh.is_zombie_or_gone(int(pid)):
                    try:
                        os.remove(os.path.join(lh.SHM_DIR, name))
                    except OSError:
                        pass

    @classmethod
    def extra_args(cls):
        env = [f"LD_PRELOAD={FAKETIME_LIB}", f"FAKETIME_TIMESTAMP_FILE={cls.clock_file}", "FAKETIME_NO_CACHE=1",
               "FAKETIME_DONT_FAKE_MONOTONIC=1"]
        return super().extra_args() + [a for e in env for a in ("--station-env", "slave=" + e)]

    def test_clock_was_stepped(self):
        """Vacuity: the slave's time stamps jump back by about 1 h during the run."""
        t_ns, seq, _ = judge.slave_joints(self.run_)
        steps = np.diff(t_ns)
        self.assertLess(int(np.min(steps)), -ns(3000), "the slave's clock was not stepped back")

    def test_slave_times_out_and_holds(self):
        kill = self.event("3=kill:mapper")
        kill_mono = int(kill["mono_ns"])
        rows = judge.station_rows(self.run_, "slave", time_column="arrival_mono_ns")
        after = [(t, st) for t, st, *_ in rows if t >= kill_mono]
        holding = [t for t, st in after if st == "holding"]
        self.assertTrue(holding, f"no 'holding' after the mapper died and the clock stepped: "
                                 f"{sorted(set(st for _, st in after))}")
        self.assertLess((holding[0] - kill_mono) * 1e-9, COMMAND_TIMEOUT_S + 0.25)


class NanCommand(HostileCase):
    """Engaged commands with a NaN target for 0.2 s at 2 s: rejected by the slave (its joints stay
    finite), recorded as sent, and the report counts them instead of refusing the recording."""

    NAME = "hostile_nan_command"
    ATTACKS = ((2.0, ["nan-target", "--duration", "0.2"]),)

    def test_report_counts_rejected_samples(self):
        self.assert_attack_ran()
        summary = self.run_.report()
        excluded = summary["counts"]["nonfinite_rows_excluded"]
        self.assertGreater(excluded.get("cartesian_command.csv", 0), 0,
                           f"no NaN command in the recording: {excluded}")
        self.assert_nothing_nonfinite()


class ForgedForce(HostileCase):
    """Force feedback on (tests/hostile/data/force_feedback_open.yaml), the demo in free space: a
    second writer forges a 100 N push on both force streams, master/force (for the operator's
    hand) and slave/wrench (the slave's contact), freshly stamped, with an energy that would pass
    any passivity controller: from 2 s for 1.5 s at the stations' 100 Hz (a latest-only mailbox
    let such a stream shadow the mapper's until the master took the mapper for silent and the
    forger's 15 N reached the hand), then from 4 s for 1.5 s as a flood at 5 kHz. The slave
    touches nothing, so every force that reaches the operator is forged: none may. The master
    station takes the force from its first writer only, the mapper the wrench only from the slave
    it follows; both count what they refused."""

    NAME = "hostile_forged_force"
    DEPLOYMENT = "tests/hostile/data/force_feedback_open.yaml"
    ATTACKS = ((2.0, ["forged-force", "--force", "100", "--direction", "-1,0,0", "--duration", "1.5"]),
               (4.0, ["forged-force", "--force", "100", "--direction", "-1,0,0", "--duration", "1.5",
                      "--rate", "5000"]))

    def test_no_forged_force_reaches_the_operator(self):
        table = self.run_.table("master_desired.csv", {"t_ns": lh.INT, "displayed_fx": lh.FLOAT,
                                                       "displayed_fy": lh.FLOAT, "displayed_fz": lh.FLOAT})
        for index in (1, 2):
            self.assert_attack_ran(index, recorded_file="master_force.csv")
            self.assert_attack_ran(index, recorded_file="slave_wrench.csv")
            t_start = self.hostile_time("forged_force_start", index)
            t_end = self.hostile_time("forged_force_end", index)
            during = (table["t_ns"] >= t_start) & (table["t_ns"] <= t_end)
            self.assertGreater(int(np.sum(during)), 100, f"master rows during attack {index}\n{self.info()}")
        displayed = np.column_stack([table["displayed_fx"], table["displayed_fy"], table["displayed_fz"]])
        self.assertEqual(float(np.abs(displayed).max()), 0.0, "a force reached the operator's hand in free space")

    def test_the_mapper_forwards_only_the_slaves_wrench(self):
        """Every force the mapper sent is zero (the slave's, in free space), and the mapper and the
        master counted the forged samples as refused."""
        guids = self.hostile_guids(1) | self.hostile_guids(2)
        sent = self.run_.table("master_force.csv", {"t_ns": lh.INT, "writer": lh.STR, "fx": lh.FLOAT,
                                                    "fy": lh.FLOAT, "fz": lh.FLOAT})
        mapper = ~np.isin(sent["writer"], list(guids))
        self.assertGreater(int(np.sum(mapper)), 300, self.info())
        forces = np.column_stack([sent["fx"], sent["fy"], sent["fz"]])[mapper]
        self.assertEqual(float(np.abs(forces).max()), 0.0, "the mapper forwarded a forged wrench")
        # Counted: every forged sample of the 100 Hz attack; of the flood, those that were not
        # dropped in the mailbox (its own samples push each other out) before the loop took them.
        first = self.hostile_guids(1)
        refused = [int(n) for n in re.findall(r"samples refused (\d+)", self.run_.log("master"))]
        self.assertTrue(refused, "no force summary in master.log")
        self.assertGreaterEqual(refused[-1], judge.writer_rows(self.run_, "master_force.csv", first) - 5,
                                "the master did not count the forged forces it refused")
        foreign = [int(n) for n in re.findall(r"slave wrenches not from the slave (\d+)", self.run_.log("mapper"))]
        self.assertTrue(foreign and foreign[-1] >= judge.writer_rows(self.run_, "slave_wrench.csv", first) - 5,
                        f"the mapper did not count the forged wrenches: {foreign}")


if __name__ == "__main__":
    lh.unittest_main()
