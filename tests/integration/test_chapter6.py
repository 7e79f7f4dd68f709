#!/usr/bin/python3
"""Chapter 6 reproduced: each constraint scenario run end to end (teleop-launch, three stations
over Fast DDS), judged from the sim master's own log (master_desired.csv) and the recording.

    TELEOP_BIN_DIR=build/bin TELEOP_ITEST_DOMAIN=151 /usr/bin/python3 tests/integration/test_chapter6.py JlaMinusX

For each constraint the test asserts that it becomes active during the run (not at its start, except
the obstacle runs, which the seed starts inside the sphere), that it holds within a stated
tolerance once reached, and that no cycle moves the master EE by more than the step bound.

Bounds (config/master/wam_constraints.yaml, 10 ms cycles):
- EE_STEP_BOUND_M: max_ee_speed 0.15 m/s bounds the EE speed in every 1 ms sub-step, so a cycle
  moves the EE at most 0.15 * 0.01 = 1.5 mm (plus rounding: 1e-5 m).
- JLA_TOLERANCE_DEG: the joint-limit row is switched in when q2 crosses -30 deg in a 1 ms
  sub-step; with the row's gain 1500/s the overshoot is the approach speed times about 1/1500 s
  plus one sub-step of motion (q2 moves < 0.1 deg per sub-step at 120 deg/s): 0.5 deg covers it.
- SPHERE_TOLERANCE_M: the sphere rows (obstacle, JVLC) are stiff springs of the transpose law, not
  hard limits: where the EE task pulls the point across, it settles past the radius by the pull
  over the row's stiffness (k |row|^2 ~ 1e5 * (0.15 * 0.45)^2 ~ 500 /s against the EE rows' 300 /s
  times their error). The EE errors of these scenarios stay below 40 mm, which puts the point at
  most a few mm past (measured 4.1 mm on jvlc_plus_x); 7 mm leaves margin without admitting a
  constraint that does not hold (a free run leaves the sphere by > 50 mm, see test_loopback.py's
  JVLC notes).
- TITAN_KINEMATIC_BOUND_M: with the kinematic driver the Titan's error at matched times is the
  DLS residual. Each cycle's DLS (100 iterations, lambda = 3.5) multiplies the error along a
  singular direction of J by rho = (lambda^2 / (sigma^2 + lambda^2))^100; the target moves by at
  most s = 0.53 mm per cycle (the master's largest step in jvlc_plus_z), so the steady residual is
  s rho / (1 - rho), and rho <= 2/3 (sigma >= 0.36 m/rad) gives <= 2 s ~ 1.1 mm: the bound (the
  seed reports 0.5 mm; the hydraulic sim driver's 30 ms lag alone adds v tau = 1.5 mm at 5 cm/s,
  so the bound also tells the two drivers apart). It bounds the 99th percentile: when the machine
  stalls, the slave takes up to 4 queued commands (its FIFO depth) in one burst, its set-point
  velocity limit then lets it move little between them, and the error reaches up to 4 s on top of
  the residual: TITAN_KINEMATIC_BURST_BOUND_M = 4 s + 2 s ~ 3.2 mm bounds the maximum (measured
  1.6 mm in one loaded run, 0.46-0.66 mm otherwise).
"""
import math
import os
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.realpath(__file__)))

import launch_harness as lh  # noqa: E402
from recording_report.percentile import percentile  # noqa: E402

EE_STEP_BOUND_M = 0.0015 + 1e-5
JLA_LIMIT_DEG = -30.0
JLA_TOLERANCE_DEG = 0.5
OBSTACLE_RADIUS_M = 0.2032
JVLC_RADIUS_M = 0.1524
SPHERE_TOLERANCE_M = 0.007
REACH_M = 0.002            # "reached": within 2 mm of the radius
START_DELAY_S = 0.5        # the scenarios' hold before the motion
TITAN_KINEMATIC_BOUND_M = 0.0011
TITAN_KINEMATIC_BURST_BOUND_M = 0.0032


class Chapter6Case(lh.LaunchRunCase):
    @classmethod
    def setUpClass(cls):
        super().setUpClass()
        if cls.run_.returncode != 0:
            raise AssertionError(f"teleop-launch failed: {cls.run_.describe()}")
        data = np.genfromtxt(cls.run_.path("master_desired.csv"), delimiter=",", names=True, dtype=None,
                             encoding=None)
        cls.log = data[np.argsort(data["t_ns"], kind="stable")]
        cls.t = (cls.log["t_ns"] - cls.log["t_ns"][0]) * 1e-9
        cls.active = cls.log["active_constraint"] != "none"

    def test_no_ee_step_over_bound(self):
        self.assertGreater(len(self.log), 300, "the sim master logged too few cycles")
        largest = float(np.max(self.log["ee_step_m"]))
        self.assertLessEqual(largest, EE_STEP_BOUND_M, f"a cycle moved the master EE by {largest * 1e3:.2f} mm")

    def first_active_s(self):
        self.assertTrue(self.active.any(), "the constraint never became active")
        return float(self.t[np.argmax(self.active)])


class JlaCase(Chapter6Case):
    def test_lock_reached_during_run_and_held(self):
        first = self.first_active_s()
        self.assertGreater(first, START_DELAY_S + 1.0, "the lock engaged at the start, not during the run")
        q2 = np.degrees(self.log["constrained_joint_rad"])
        self.assertGreater(float(q2[0]), JLA_LIMIT_DEG + 5.0, "the run starts near the lock")
        after = q2[np.argmax(self.active):]
        self.assertGreaterEqual(float(np.min(after)), JLA_LIMIT_DEG - JLA_TOLERANCE_DEG, "q2 went past the lock")
        self.assertLessEqual(float(np.max(after)), JLA_LIMIT_DEG + JLA_TOLERANCE_DEG,
                             "q2 left the lock while the EE kept pulling it there")


JlaMinusX = lh.case_class("JlaMinusX", JlaCase, NAME="ch6_jla_minus_x", SCENARIO="config/scenarios/jla_minus_x.yaml")
JlaPlusY = lh.case_class("JlaPlusY", JlaCase, NAME="ch6_jla_plus_y", SCENARIO="config/scenarios/jla_plus_y.yaml")


class ObstaclePlusZ(Chapter6Case):
    NAME = "ch6_obstacle_plus_z"
    SCENARIO = "config/scenarios/obstacle_plus_z.yaml"

    def test_starts_inside_reaches_threshold_and_stays_out(self):
        d = self.log["obstacle_distance_m"]
        self.assertLess(float(d[0]), OBSTACLE_RADIUS_M - 0.01, "the seed's run starts inside the sphere")
        self.assertTrue(self.active[0] or self.active[1], "the row should act from the start (inside)")
        reached = d >= OBSTACLE_RADIUS_M - REACH_M
        self.assertTrue(reached.any(), "the avoiding point never reached the threshold")
        self.assertLess(float(self.t[np.argmax(reached)]), 3.0, "the threshold was reached too late")
        after = d[np.argmax(reached):]
        self.assertGreaterEqual(float(np.min(after)), OBSTACLE_RADIUS_M - SPHERE_TOLERANCE_M,
                                "the avoiding point went back into the sphere")
        # Rises smoothly: no cycle moves the distance by more than the EE step bound allows the arm.
        self.assertLess(float(np.max(np.abs(np.diff(d)))), 0.003, "the distance jumped")


class JvlcCase(Chapter6Case):
    def test_joint_four_reaches_sphere_during_run_and_stays(self):
        first = self.first_active_s()
        self.assertGreater(first, START_DELAY_S + 1.0, "JVLC engaged at the start, not during the run")
        d = self.log["joint_four_distance_m"]
        self.assertGreaterEqual(float(np.max(d)), JVLC_RADIUS_M - REACH_M, "joint four never reached its sphere")
        self.assertLessEqual(float(np.max(d)), JVLC_RADIUS_M + SPHERE_TOLERANCE_M, "joint four left its sphere")


JvlcPlusZ = lh.case_class("JvlcPlusZ", JvlcCase, NAME="ch6_jvlc_plus_z", SCENARIO="config/scenarios/jvlc_plus_z.yaml")
JvlcPlusX = lh.case_class("JvlcPlusX", JvlcCase, NAME="ch6_jvlc_plus_x", SCENARIO="config/scenarios/jvlc_plus_x.yaml")


class TitanKinematic(JvlcCase):
    """jvlc_plus_z with the kinematic slave driver and the seed's DLS damping 3.5: the Titan's EE
    error at matched times (slave EE vs the target of the command it followed) stays within
    TITAN_KINEMATIC_BOUND_M. Run on the default deployment (the sim driver): the scenario's own
    slave_driver makes the slave run the kinematic one, which the bound tells apart."""

    NAME = "ch6_titan_kinematic"
    SCENARIO = "config/scenarios/titan_kinematic_lambda35.yaml"

    def test_the_scenario_chose_the_kinematic_driver(self):
        log = self.run_.log("slave")
        self.assertIn("runs the kinematic driver (the deployment says sim)", log)
        self.assertIn("(driver kinematic)", log)

    def test_titan_error_within_bound(self):
        tracking = self.run_.report()["slave_tracking"]
        self.assertTrue(tracking["available"], tracking)
        self.assertGreater(tracking["samples"], 300, tracking)
        self.assertLessEqual(tracking["max_m"], TITAN_KINEMATIC_BURST_BOUND_M, tracking)
        # At matched times, straight from the CSVs: slave EE vs the target of its command.
        commands = self.run_.commands()
        target = {int(s): (x, y, z) for s, x, y, z in zip(commands["source_t_ns"], commands["x"], commands["y"],
                                                          commands["z"])}
        slave = self.run_.slave_ee()
        errors = [np.linalg.norm(np.array([x, y, z]) - np.array(target[int(s)]))
                  for s, x, y, z in zip(slave["source_t_ns"], slave["x"], slave["y"], slave["z"]) if int(s) in target]
        self.assertGreater(len(errors), 300)
        p99 = percentile(errors, 0.99)
        self.assertLessEqual(p99, TITAN_KINEMATIC_BOUND_M, f"99th percentile Titan error {p99 * 1e3:.2f} mm")


if __name__ == "__main__":
    lh.unittest_main()
