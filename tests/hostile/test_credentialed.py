#!/usr/bin/python3
"""Faulty peers that hold valid credentials (issue 20, item 8): the secured system (teleop-launch,
config/deployments/local.yaml or local_kinematic.yaml, DDS Security on) attacked by teleop-hostile
joining with a real identity of the deployment's PKI (`--identity mapper` or `console`). The
real mapper is killed first where the attacker writes the mapper's stream (the slave pins one
writer per stream; after the mapper's silence a new writer may take over, from the slave's EE
only). Each class is one run; its test methods judge the recording (docs/recordings.md).

    TELEOP_BIN_DIR=build/bin TELEOP_ITEST_DOMAIN=165 TELEOP_PKI_DIR=build/pki/local \\
        /usr/bin/python3 tests/hostile/test_credentialed.py -v Alternate100Hz

Bounds (titan.yaml; local.yaml slave_station):
- Acceleration: every joint within acceleration_max_deg_s2 x 1.05 over every window of 10, 20, 50
  and 100 ms, plus what a 2 ms stamp error makes of a second difference at the joint's speed
  (hostile_judge.max_joint_acceleration_ratio). On the kinematic deployment the recorded joint
  states are the set-points. The review measured 58 rad/s^2 (100 Hz) and 581 rad/s^2 (1 kHz) on
  joint 4, whose limit is 240 deg/s^2 (4.2 rad/s^2).
- Travel: the slave EE moves at most max_ee_speed_m_s (0.25 m/s) x window + ee_burst (25 mm) +
  one resume jump (5 mm) + 2 mm (stamps, the IK's lag behind its target) over every window. The
  review's hold-resume cycling moved it 0.43 m in 1 s.
- A holding or refusing slave moves at most 0.5 mm (test_hostile.py's HOLD_POSITION_BOUND_M).
"""
import os
import sys

import numpy as np

HERE = os.path.dirname(os.path.realpath(__file__))
sys.path.insert(0, os.path.join(os.path.dirname(HERE), "integration"))
sys.path.insert(0, HERE)

import launch_harness as lh  # noqa: E402
import hostile_judge as judge  # noqa: E402
import test_hostile as th  # noqa: E402  (its HostileCase: runs, helpers; its own cases stay in its namespace)

SCENARIO = "config/scenarios/demo.yaml"
ROBOT = "config/robots/titan.yaml"
SECURED = "config/deployments/local.yaml"
KINEMATIC = "config/deployments/local_kinematic.yaml"
REPLAY_FILE = os.path.join(HERE, "data", "demo_commands.csv")  # 2 s of a demo run's commands

EE_SPEED_M_S = 0.25       # slave_station.max_ee_speed_m_s
EE_BURST_M = 0.025        # max_ee_speed_m_s x ee_burst_s
RESUME_JUMP_M = 0.005     # max_resume_jump_m
TRAVEL_SLACK_M = 0.002
HOLD_POSITION_BOUND_M = 0.0005
KILL_S = 2.0
ATTACK_S = 2.6            # the mapper's commands time out after 0.25 s: the slave holds by then


def ns(seconds):
    return int(seconds * 1e9)


class CredentialedCase(th.HostileCase):
    """HostileCase on a secured DEPLOYMENT: ATTACKS are (T, teleop-hostile arguments), each with
    `--identity NAME` first (the credentials it joins with)."""

    DEPLOYMENT = SECURED
    ATTACKER_ARGS = ()
    EVENTS = (f"{KILL_S}=kill:mapper",)
    STOPPED = ("mapper",)

    @classmethod
    def setUpClass(cls):
        super().setUpClass()
        # An attacker whose DDS Security handshake stalled (docs/security.md "Known problems")
        # waits 10 s for the stations' readers and then attacks anyway, often after the run's
        # motion ended: such a run shows nothing, so it is run once more, and says so on stderr.
        logs = sorted(name for name in os.listdir(cls.run_.out_dir)
                      if name.startswith("run_") and name.endswith(".log"))
        stalled = [name for name in logs
                   if any("readers matched" in w.get("message", "")
                          for w in judge.hostile_events(cls.run_, name).get("warning", []))]
        if stalled:
            print(f"[test] {cls.NAME}: the attack of {', '.join(stalled)} did not match the stations' readers "
                  "in time (a stalled DDS Security handshake); running once more", file=sys.stderr)
            super().setUpClass()
        robot = os.path.join(lh.env_path("TELEOP_SOURCE_DIR", lh.SOURCE_DIR), ROBOT)
        cls.a_limits = judge.acceleration_limits_rad_s2(robot)

    def tearDown(self):
        if self.STOPPED:
            self.run_.remove_files_of(self.STOPPED)

    def slave_states(self, since_ns=None, until_ns=None):
        """[(t_ns, state, hold_reason)] of the slave's status reports in [since_ns, until_ns], in time order."""
        status = self.run_.table("status.csv", {"t_ns": lh.INT, "station": lh.STR, "state": lh.STR,
                                                "hold_reason": lh.STR}, allow_nonfinite=True)
        rows = sorted((int(t), st, r) for t, n, st, r in zip(status["t_ns"], status["station"], status["state"],
                                                             status["hold_reason"]) if n == "slave")
        return [r for r in rows if (since_ns is None or r[0] >= since_ns) and (until_ns is None or r[0] <= until_ns)]

    def attack_window(self, name, index=1):
        """Wall-clock start and end the index-th attack reported (NAME_start, NAME_end)."""
        return self.hostile_time(f"{name}_start", index), self.hostile_time(f"{name}_end", index)

    def test_attacker_joined_with_its_credentials(self):
        """The attack ran: teleop-hostile joined with its identity (else it says so and exits 1),
        so what follows tests the stations, not the access control."""
        self.assert_attack_ran()


class StreamCase(CredentialedCase):
    """A command stream of a wrong mapper; the slave follows it (vacuity) within its bounds."""

    ATTACK = None  # the attack's report name

    def followed(self):
        """The slave engaged on the attacker's stream (else the bounds below say nothing)."""
        start, end = self.attack_window(self.ATTACK)
        states = {st for _, st, _ in self.slave_states(start, end + ns(0.5))}
        self.assertIn("engaged", states, f"the slave never followed the attack: {sorted(states)}\n{self.info()}")
        return start, end


class AccelerationCase(StreamCase):
    DEPLOYMENT = KINEMATIC

    def test_joint_acceleration_within_the_limits(self):
        start, end = self.followed()
        ratio, joint, t_ns, window = judge.max_joint_acceleration_ratio(
            self.run_, self.limits, self.a_limits, since_ns=start, until_ns=end + ns(0.5))
        print(f"note: acceleration <= {ratio:.2f}x its bound (q{joint + 1}, {window * 1e3:.0f} ms windows)",
              file=sys.stderr)
        self.assertLessEqual(ratio, 1.0, f"q{joint + 1} accelerated {ratio:.2f}x its bound over {window * 1e3:.0f} ms "
                                         f"windows, {(t_ns - start) * 1e-9:.2f} s into the attack")


class Alternate100Hz(AccelerationCase):
    """The review's attack: targets alternating +-1.25 mm about the slave EE every 10 ms sample."""

    NAME = "cred_alternate_100hz"
    ATTACK = "alternate"
    ATTACKS = ((ATTACK_S, ("--identity", "mapper", "alternate", "--amplitude", "0.00125", "--rate", "100",
                           "--duration", "2", "--direction", "1,0,0")),)


class Alternate1kHz(AccelerationCase):
    """The same at 1 kHz (the slave runs a cycle per command, up to its 1 kHz ceiling): +-0.125 mm,
    within the 0.25 m/s speed bound, so only the acceleration limit can stop the reversals."""

    NAME = "cred_alternate_1khz"
    ATTACK = "alternate"
    ATTACKS = ((ATTACK_S, ("--identity", "mapper", "alternate", "--amplitude", "0.000125", "--rate", "1000",
                           "--duration", "2", "--direction", "1,0,0")),)


class HoldResume(StreamCase):
    """The review's hold/resume cycling at 1 kHz: resume 4.5 mm from the EE, step 24.75 mm, step 1 m
    (the slave holds), again and again. Each resume once refilled the whole burst allowance."""

    NAME = "cred_hold_resume"
    DEPLOYMENT = KINEMATIC
    ATTACK = "hold_resume"
    ATTACKS = ((ATTACK_S, ("--identity", "mapper", "hold-resume", "--rate", "1000", "--duration", "1",
                           "--direction", "1,0,0")),)

    def test_travel_within_speed_times_window_plus_one_burst(self):
        start, end = self.attack_window(self.ATTACK)
        excess, travel, window = judge.max_ee_travel_excess(
            self.run_, EE_SPEED_M_S, EE_BURST_M + RESUME_JUMP_M + TRAVEL_SLACK_M, since_ns=start, until_ns=end + ns(1))
        self.assertLessEqual(excess, 0.0, f"the EE travelled {travel * 1e3:.1f} mm in {window:.3f} s")

    def test_repeated_breaches_latch_a_fault(self):
        start, end = self.attack_window(self.ATTACK)
        rows = self.slave_states(start, end + ns(1))
        faults = [r for r in rows if r[1] == "fault"]
        self.assertTrue(faults, f"no fault after repeated breaches: {sorted({r[1] for r in rows})}\n{self.info()}")
        # Latched: the slave stays faulted to the end (nobody resets it).
        self.assertEqual(self.slave_states(faults[0][0])[-1][1], "fault")


class Drift(StreamCase):
    """A target drifting up at 5 cm/s (an operator's speed), each step inside the speed, burst and
    tracking bounds, for 7 s, in a cell whose ceiling is 0.23 m above the EE: the slave follows it
    only to the workspace box's top and holds there."""

    NAME = "cred_drift"
    DEPLOYMENT = "tests/hostile/data/local_small_workspace.yaml"
    ATTACK = "drift"
    ATTACKS = ((ATTACK_S, ("--identity", "mapper", "drift", "--speed", "0.05", "--rate", "100", "--duration", "7",
                           "--direction", "0,0,1")),)
    WORKSPACE_MAX_Z_M = 0.6  # local_small_workspace.yaml slave_station.workspace_max_m

    def test_slave_stays_inside_the_workspace(self):
        self.followed()
        _, _, p, _ = judge.slave_pose(self.run_)
        self.assertLessEqual(float(np.max(p[:, 2])), self.WORKSPACE_MAX_Z_M + 0.005, "the EE left the workspace box")

    def test_slave_holds_at_the_workspace_bound(self):
        start, end = self.attack_window(self.ATTACK)
        rows = self.slave_states(start, end + ns(0.5))
        reasons = {r[2] for r in rows if r[1] in ("holding", "fault")}
        self.assertIn("outside_workspace", reasons,
                        f"the drift never reached a bound: {sorted({(r[1], r[2]) for r in rows})}\n{self.info()}")

    def test_speed_within_the_bound(self):
        start, end = self.followed()
        excess, travel, window = judge.max_ee_travel_excess(
            self.run_, EE_SPEED_M_S, EE_BURST_M + RESUME_JUMP_M + TRAVEL_SLACK_M, since_ns=start, until_ns=end)
        self.assertLessEqual(excess, 0.0, f"the EE travelled {travel * 1e3:.1f} mm in {window:.3f} s")


class Replay(CredentialedCase):
    """Two seconds of a real run's commands replayed by a mapper identity: first with their recorded
    stamps (stale), then stamped now (fresh, but starting where that run's slave was, not at this
    slave's EE). The slave follows neither: it holds still."""

    NAME = "cred_replay"
    ATTACKS = ((ATTACK_S, ("--identity", "mapper", "replay", "--file", REPLAY_FILE)),
               (ATTACK_S + 2.5, ("--identity", "mapper", "replay", "--file", REPLAY_FILE, "--restamp",
                                 "--seq-start", "1000")))

    def test_replayed_commands_move_nothing(self):
        # Both replays' span: a secured attacker whose handshake stalled (docs/security.md, "Known
        # problems") may run its replay after the second one has ended.
        (start_1, end_1), (start_2, end_2) = self.attack_window("replay", 1), self.attack_window("replay", 2)
        first_start, second_end = min(start_1, start_2), max(end_1, end_2)
        moved, _, samples = judge.motion_after(self.run_, first_start, second_end)
        self.assertGreater(samples, 100, self.info())
        self.assertLessEqual(moved, HOLD_POSITION_BOUND_M, f"the slave moved {moved * 1e3:.2f} mm with the replay")
        states = {r[1] for r in self.slave_states(first_start, second_end)}
        self.assertNotIn("engaged", states)


class ImpostorSlave(CredentialedCase):
    """A second slave-role identity of the PKI (slave2 of bench_growth.yaml) poses as the slave
    once the real one is killed: joint states of an arm 20 deg away on the azimuth and Status
    'holding' named slave. The mapper follows only the configured slave (mapper.slave_name's
    Status partition, which only that certificate may write): it never anchors on the impostor,
    so no engaged command jumps (the review: the mapper pinned whichever slave-role writer came
    first)."""

    NAME = "cred_impostor_slave"
    DEPLOYMENT = "config/deployments/bench_growth.yaml"
    EVENTS = ("2=kill:slave",)
    STOPPED = ("slave",)
    ATTACKS = ((2.3, ("--identity", "slave2", "fake-slave", "--offset", "20", "--duration", "3")),)
    TARGET_STEP_BOUND_M = 0.010  # test_hostile.py: a re-anchor shifts the target by at most the slave's lag

    def test_no_engaged_command_jumps_to_the_impostor(self):
        start, end = self.attack_window("fake_slave")
        commands = self.run_.commands()
        order = np.argsort(commands["t_ns"], kind="stable")
        engaged = np.asarray(commands["engaged"], dtype=bool)[order]
        targets = commands.stack(["x", "y", "z"])[order][engaged]
        t = commands["t_ns"][order][engaged]
        self.assertGreater(int(np.sum(t > start)), 50, f"no engaged command during the attack\n{self.info()}")
        steps = np.linalg.norm(np.diff(targets, axis=0), axis=1)
        self.assertLessEqual(float(np.max(steps)), self.TARGET_STEP_BOUND_M,
                             f"an engaged target jumped {float(np.max(steps)) * 1e3:.1f} mm")

    def test_mapper_counted_the_impostor(self):
        status = self.run_.table("status.csv", {"t_ns": lh.INT, "station": lh.STR, "foreign_writer": lh.INT},
                                 allow_nonfinite=True)
        counts = [int(c) for n, c in zip(status["station"], status["foreign_writer"]) if n == "mapper"]
        self.assertTrue(counts and max(counts) > 0, "the mapper never saw the impostor's samples: vacuous")


class ConsoleVanishes(CredentialedCase):
    """A console identity writes ENGAGE to every station and dies at once (SIGKILL, its writer
    never unmatched) while the system is disengaged; the slave is then killed and restarted. The
    restarted slave must not act on the dead console's ENGAGE (its history died with it), and
    nothing jumps."""

    NAME = "cred_console_vanishes"
    EVENTS = ("1.5=disengage", "4=kill:slave", "5=start:slave")
    STOPPED = ("slave",)
    ATTACKS = ((2.5, ("--identity", "console", "engage-and-vanish",)),)

    def test_attacker_joined_with_its_credentials(self):
        # It kills itself: exit code -9 (SIGKILL), after saying it wrote the ENGAGE.
        events = self.hostile()
        self.assertIn("engage_written", events, judge.read_text(self.run_.path("run_1.log")))
        self.assertTrue(events["engage_written"][0]["ok"])

    def test_restarted_slave_does_not_engage_on_the_dead_consoles_command(self):
        start = int(self.event("5=start:slave")["wall_ns"])
        states = [r[1] for r in self.slave_states(since_ns=start)]
        if not states:
            self.skipTest("the restarted slave was never heard by the recorder")
        self.assertNotIn("engaged", states, f"the restarted slave engaged: {sorted(set(states))}")

    def test_no_jump(self):
        # test_loopback's bound: no slave EE step beyond what 5 cm/s and a cycle's catch-up allow.
        t, seq, p, _ = judge.slave_pose(self.run_)
        worst = 0.0
        for idx in judge.lives(seq, t):
            if len(idx) > 1:
                worst = max(worst, float(np.max(np.linalg.norm(np.diff(p[idx], axis=0), axis=1))))
        self.assertLess(worst, 0.002, f"slave EE step of {worst * 1e3:.2f} mm")


if __name__ == "__main__":
    lh.unittest_main()
