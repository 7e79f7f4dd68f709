"""Force feedback through the three stations (teleop-launch, the secured local deployment with
force_feedback on, config/deployments/local_force_feedback.yaml): the slave's simulated arm meets
a wall (config/scenarios/contact_wall_plus_x.yaml), the operator's modelled hand feels it, within
the force bounds, never once an e-stop holds, and the channel stays passive with the passivity
controllers on (docs/bilateral.md).

The sim master logs what it displayed each cycle (master_desired.csv: displayed_fx..fz, the
device position desired_x.. and the hand's path path_x..); the slave's EE is recorded
(slave_ee.csv), with both force streams (slave_wrench.csv, master_force.csv); each station's last
log line gives its channel energies.
"""
import os
import re
import sys

import numpy as np

HERE = os.path.dirname(os.path.realpath(__file__))
sys.path.insert(0, HERE)
sys.path.insert(0, os.path.join(os.path.dirname(HERE), "hostile"))
import launch_harness as lh  # noqa: E402
import hostile_judge as judge  # noqa: E402

DEPLOYMENT = "config/deployments/local_force_feedback.yaml"
NO_PASSIVITY = "tests/integration/data/force_feedback_no_passivity.yaml"
SCENARIO = "config/scenarios/contact_wall_plus_x.yaml"
WALL_X = 1.4459      # the scenario's wall, slave base frame [m]
MAX_FORCE_N = 15.0   # the deployment's max_force_n
FORCE_SCALE = 0.1    # the deployment's force_scale
MAX_RATE_N_S = 200.0   # tests/integration/data/force_feedback_no_passivity.yaml
CYCLE_S = 0.01       # the master's rate
ROBOT = "config/robots/titan.yaml"
EE_SPEED_M_S = 0.25  # slave_station.max_ee_speed_m_s
EE_BURST_M = 0.025   # max_ee_speed_m_s x ee_burst_s
TRAVEL_SLACK_M = 0.002
ENERGY = re.compile(r"channel energy in ([0-9.]+) J / out ([0-9.]+) J")


def displayed(run):
    """(t_ns, force [N] per row, device x, path x) of the sim master's log, in time order."""
    table = run.table("master_desired.csv", {"t_ns": lh.INT, "displayed_fx": lh.FLOAT, "displayed_fy": lh.FLOAT,
                                             "displayed_fz": lh.FLOAT, "desired_x": lh.FLOAT, "path_x": lh.FLOAT})
    order = np.argsort(table["t_ns"], kind="stable")
    force = np.column_stack([table["displayed_fx"], table["displayed_fy"], table["displayed_fz"]])[order]
    return table["t_ns"][order], force, table["desired_x"][order], table["path_x"][order]


def channel_energy(run, station):
    """(E_in, E_out) [J] of the station's port, from its last log line."""
    found = ENERGY.findall(run.log(station))
    if not found:
        raise AssertionError(f"no channel energy in {station}.log\n{run.describe()}")
    return tuple(float(v) for v in found[-1])


class ForceFeedbackCase(lh.LaunchRunCase):
    SCENARIO = SCENARIO
    DEPLOYMENT = DEPLOYMENT
    PASSIVITY = True

    def test_run_completed(self):
        self.assertFalse(self.run_.timed_out, self.info())
        self.assertEqual(self.run_.returncode, 0, self.info())

    def test_no_processes_left(self):
        self.assertEqual(self.run_.leftover, [], "processes of this run still alive after the launcher ended")

    def test_the_operator_feels_the_wall(self):
        """While the slave presses on the wall the operator's hand is pushed back (-x, against the
        motion), by more than a touch; in free space, before the slave reaches the wall, by
        nothing."""
        t_ns, force, _, _ = displayed(self.run_)
        ee = self.run_.slave_ee()
        self.assertGreater(len(t_ns), 100, self.info())
        first_contact = ee["t_ns"][np.argmax(ee["x"] > WALL_X)] if np.any(ee["x"] > WALL_X) else None
        self.assertIsNotNone(first_contact, f"the slave never reached the wall at x = {WALL_X}\n{self.info()}")
        before = force[t_ns < first_contact - 50_000_000]
        self.assertGreater(len(before), 50, self.info())
        self.assertEqual(np.abs(before).max(), 0.0, "a force before the slave touched anything")
        self.assertLess(force[:, 0].min(), -3.0, f"the wall was not felt: strongest push {force[:, 0].min():.2f} N")
        # The wall pushes along its normal only; the master's passivity controller damps along
        # the force, never the device's motion across it.
        self.assertLess(np.abs(force[:, 1:]).max(), 0.5, "a force across the wall's normal")

    def test_the_recorded_force_is_the_slave_wrench_mapped_back(self):
        """The recording holds both force streams (slave_wrench.csv, master_force.csv); each force
        the mapper sent is the slave's wrench of the same measurement, mapped back to the master's
        frame: force_scale R^T f_slave (R = run.json's slave_base_R_master_base)."""
        columns = {"measured_t_ns": lh.INT, "fx": lh.FLOAT, "fy": lh.FLOAT, "fz": lh.FLOAT}
        wrench = self.run_.table("slave_wrench.csv", columns)
        sent = self.run_.table("master_force.csv", columns)
        rotation = np.array(self.run_.run_json()["slave_base_R_master_base"])
        by_time = {int(t): np.array([x, y, z]) for t, x, y, z in
                   zip(wrench["measured_t_ns"], wrench["fx"], wrench["fy"], wrench["fz"])}
        matched = pressing = 0
        for t, x, y, z in zip(sent["measured_t_ns"], sent["fx"], sent["fy"], sent["fz"]):
            if int(t) not in by_time:
                continue
            matched += 1
            expected = FORCE_SCALE * rotation.T @ by_time[int(t)]
            pressing += np.linalg.norm(expected) > 1.0
            np.testing.assert_allclose([x, y, z], expected, rtol=1e-6, atol=1e-6)
        self.assertGreater(matched, 0.9 * len(sent["fx"]), "forces sent that match no recorded slave wrench")
        self.assertGreater(pressing, 5, "no force of the contact was sent: the test shows nothing")

    def test_the_slave_keeps_its_motion_bounds(self):
        """The slave's bounds hold with force feedback on: the passivity yield (or, without it, the
        bouncing) moves the target, and every bound judges the target with it. Joint speed and
        acceleration within the robot file's limits (the kinematic slave's joint states are its
        set-points), the EE's travel within speed x window + one burst, over every window."""
        source = lh.env_path("TELEOP_SOURCE_DIR", lh.SOURCE_DIR)
        limits = judge.velocity_limits_rad_s(os.path.join(source, ROBOT))
        ratio, joint, _ = judge.max_joint_velocity_ratio(self.run_, limits)
        self.assertLessEqual(ratio, 1.05, f"q{joint + 1} at {ratio:.2f}x its velocity limit")
        ratio, joint, _, window = judge.max_joint_acceleration_ratio(
            self.run_, limits, judge.acceleration_limits_rad_s2(os.path.join(source, ROBOT)))
        self.assertLessEqual(ratio, 1.0, f"q{joint + 1} at {ratio:.2f}x its acceleration bound ({window * 1e3:.0f} ms)")
        excess, travel, window = judge.max_ee_travel_excess(self.run_, EE_SPEED_M_S, EE_BURST_M + TRAVEL_SLACK_M)
        self.assertLessEqual(excess, 0.0, f"the EE travelled {travel * 1e3:.1f} mm in {window:.3f} s")

    def test_the_force_stays_within_its_bound(self):
        _, force, _, _ = displayed(self.run_)
        self.assertLessEqual(np.linalg.norm(force, axis=1).max(), MAX_FORCE_N + 1e-9)


class ContactWithPassivity(ForceFeedbackCase):
    """Passivity control on (the deployment's default): the wall felt at the impact, the bound, and
    the channel passive as both stations book it."""
    NAME = "force_feedback_passivity"

    def test_the_channel_stays_passive(self):
        """Each port's output within the other side's input (the controllers' rule, checked on
        what the stations booked): E_out(master) <= E_in(slave), E_out(slave) <= E_in(master)."""
        master_in, master_out = channel_energy(self.run_, "master")
        slave_in, slave_out = channel_energy(self.run_, "slave")
        self.assertGreater(slave_out, 0.05, "no energy went into the wall: the test shows nothing")
        self.assertLessEqual(master_out, slave_in + 0.02, (master_in, master_out, slave_in, slave_out))
        self.assertLessEqual(slave_out, master_in + 0.02, (master_in, master_out, slave_in, slave_out))


class MapperKilledWhilePressing(ForceFeedbackCase):
    """The mapper is killed (SIGKILL) while the slave bounces on the wall (passivity off, so the
    hand is pushed most of the time): the force stream ends, and the hand gets nothing from
    max_age_s after the last sample could have been measured (the kill) on, although the master
    station never hears why."""
    NAME = "force_feedback_mapper_killed"
    DEPLOYMENT = NO_PASSIVITY
    PASSIVITY = False
    EVENTS = ("2.6=kill:mapper",)
    MAX_AGE_S = 0.05  # the deployment's force_feedback.max_age_s

    def test_the_force_ends_within_its_max_age(self):
        t_kill = self.event_ns("2.6=kill:mapper")
        t_ns, force, _, _ = displayed(self.run_)
        pressing = force[(t_ns < t_kill) & (t_ns > t_kill - 500_000_000)]
        self.assertGreater(np.abs(pressing).max(), 1.0, "no force before the kill: the test shows nothing")
        # The last sample was measured before the kill; max_age_s later the gate closes; a row
        # shows the previous cycle's force: one cycle more, and the launcher's event stamp.
        after = force[t_ns >= t_kill + (self.MAX_AGE_S + 2 * CYCLE_S) * 1e9]
        self.assertGreater(len(after), 20, self.info())
        self.assertEqual(np.abs(after).max(), 0.0, "a force reached the operator after its stream died")


class ContactWithoutPassivity(ForceFeedbackCase):
    """Passivity control off: the contact bounces over the loop's delay (so the hand is pushed most
    of the time), but the force the operator gets stays within its norm and rate bounds (the bounds
    catch it); an e-stop while it bounces: nothing reaches the hand from the cycle after the master
    latched it."""
    NAME = "force_feedback_no_passivity"
    DEPLOYMENT = NO_PASSIVITY
    PASSIVITY = False
    EVENTS = ("2.8=estop",)

    def test_nothing_reaches_the_hand_once_estopped(self):
        estopped = [t for t, n, st in zip(self.run_.status()["t_ns"], self.run_.status()["station"],
                                          self.run_.status()["state"]) if n == "master" and st == "estopped"]
        self.assertTrue(estopped, f"the master never reported the e-stop\n{self.info()}")
        t_ns, force, _, _ = displayed(self.run_)
        pressing = force[(t_ns < min(estopped)) & (t_ns > min(estopped) - 500_000_000)]
        self.assertGreater(np.abs(pressing).max(), 1.0, "no force just before the e-stop: the test shows nothing")
        # A row shows the force displayed in the cycle before it; the e-stop's Status goes out in
        # the cycle that latched it: two cycles later the force must be zero, and stay so.
        after = force[t_ns >= min(estopped) + 2 * CYCLE_S * 1e9]
        self.assertGreater(len(after), 20, self.info())
        self.assertEqual(np.abs(after).max(), 0.0, "a force reached the operator after the e-stop")


    def test_the_force_changes_within_its_rate_bound(self):
        t_ns, force, _, _ = displayed(self.run_)
        # Until the e-stop (which zeroes the force at once, by design).
        keep = t_ns < self.event_ns("2.8=estop")
        t_ns, force = t_ns[keep], force[keep]
        step = np.linalg.norm(np.diff(force, axis=0), axis=1)
        dt = np.diff(t_ns) * 1e-9
        # The bound is per master cycle (its nominal period): a late cycle's step is still one step.
        self.assertLessEqual(step.max(), MAX_RATE_N_S * CYCLE_S + 1e-6,
                             f"largest change {step.max():.3f} N in one cycle (dt {dt[np.argmax(step)]:.4f} s)")
        # The bound was reached (the contact asks for faster changes): the test can fail.
        self.assertGreater(step.max(), 0.9 * MAX_RATE_N_S * CYCLE_S, f"largest change {step.max():.3f} N")


if __name__ == "__main__":
    lh.unittest_main()
