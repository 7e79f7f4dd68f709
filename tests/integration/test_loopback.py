#!/usr/bin/python3
"""Multi-process loopback tests: teleop-launch runs master station, mapper and slave station as
separate processes on this host over Fast DDS (each run on its own DDS domain) and the tests
judge the run from what the launcher recorded (docs/recordings.md) and from teleop-report's
summary.json (docs/report.md).

One test class per run; ctest runs one class per test (tests/integration/CMakeLists.txt):

    TELEOP_BIN_DIR=build/bin TELEOP_ITEST_DOMAIN=120 /usr/bin/python3 tests/integration/test_loopback.py TrackingDemo

Environment: TELEOP_BIN_DIR (teleop-launch and the stations), TELEOP_ITEST_DOMAIN (the DDS domain
id of the run), TELEOP_ITEST_WORK_DIR (where the run folders go; default ./itest_runs).

Bounds used throughout (local.yaml: 100 Hz loops, DLS damping 3.5, sim slave with a first-order
lag of time constant tau = 0.03 s, command timeout 0.25 s; scenarios at 4-5 cm/s):
- The slave follows the mapped master path late. Along a straight line a lag keeps the slave EE
  on the line; at a 90 degree corner (demo.yaml's box, 5 then 4 cm/s) a first-order lag of time
  constant T cuts the corner by about 0.017 m/s * T. The slave's total lag T is the sim arm's
  tau = 0.03 s plus its set-point's lag behind the target (DLS with damping 3.5 does not converge
  within one cycle in the arm's weak directions, and the velocity limits cut steps): about
  0.1-0.15 s, so 1.7-2.5 mm at a corner. LAG_FREE_BOUND_M = 3 mm ("a few mm") bounds the
  distance of each slave EE point from the scaled, indexed master path.
- At matching source times the slave is behind by v * T plus the pipeline delay (one slave cycle):
  at 5 cm/s, 0.05 * (0.1 to 0.15 s) = 5-7.5 mm; LAGGED_BOUND_M = 10 mm.
- After the motion the scenario holds still for settle_s = 1 s (33 tau): the final displacements
  agree within FINAL_BOUND_M = 1 mm (the IK's tolerance and one master sample of motion).
"""
import math
import os
import sys
import unittest

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.realpath(__file__)))

import launch_harness as lh  # noqa: E402
from recording_report.analysis import MasterPath  # noqa: E402

HERE = os.path.dirname(os.path.realpath(__file__))
DATA = os.path.join(HERE, "data")

LAG_FREE_BOUND_M = 0.003
LAGGED_BOUND_M = 0.010
FINAL_BOUND_M = 0.001
# End-to-end latency (master sample to slave command applied) on one host is the mapper's poll
# (0.5 ms) plus the slave's 10 ms cycle plus DDS (< 0.1 ms, toolchain notes): about 10 ms. 50 ms is
# a sanity bound against a broken pipeline (samples queued for several cycles), not a speed test.
LATENCY_P99_BOUND_MS = 50.0
# The slave's time constant and a margin for its 100 Hz loop on a loaded machine: after this the
# sim arm has converged to its set-point within microns (exp(-0.3 / 0.03) = 5e-5).
SETTLE_S = 0.3
# Largest slave EE step between consecutive slave samples (one 10 ms cycle): 5 cm/s is 0.5 mm per
# cycle; a late cycle's catch-up is allowed 4x that. The Titan's velocity limits (40-90 deg/s at up
# to 2 m reach) would allow about 1 cm per cycle, so this bound is what catches a jump.
MAX_STEP_M = 0.002
# Joint four's centre may leave the 6 in JVLC sphere by at most this much (docs/ik_master.md:
# under the transpose law the constraint row is a stiff spring, not a hard limit; with a 0.4 m
# line pulling the EE it let joint four out by up to 22 mm, the unit test asserts 25 mm; DLS keeps
# it within 1 mm). jvlc_plus_x now runs 6 s from its own start pose and keeps joint four on the
# sphere for 2.5 s while the EE error stays below 40 mm (measured 4.1 mm past the radius): 7 mm,
# as tests/integration/test_chapter6.py.
JVLC_RADIUS_M = 0.1524
JVLC_TOLERANCE_M = 0.007


def domain_id():
    return lh.test_domain_id()


def rot_z(deg):
    c, s = math.cos(math.radians(deg)), math.sin(math.radians(deg))
    return np.array([[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]])


class RunCase(lh.LaunchRunCase):
    """Runs the scenario once for the class; the test methods judge the recording."""

    STOPPED = ()           # stations stopped or killed on purpose by an --at event
    SCALE = 1.0            # C expected by the test (from the deployment it uses)
    INDEX_YAW_DEG = 0.0    # index rotation expected by the test: about z

    # --- helpers
    @property
    def R(self):
        return rot_z(self.INDEX_YAW_DEG)

    def summary(self):
        if not hasattr(type(self), "summary_"):
            type(self).summary_ = self.run_.report()
        return type(self).summary_

    # --- checks shared by every run
    def test_run_ends_and_exits_0(self):
        self.assertFalse(self.run_.timed_out, self.info())
        self.assertEqual(self.run_.returncode, 0, self.info())
        run = self.run_.run_json()
        self.assertEqual(run["result"], "ok", self.info())
        for station in lh.STATIONS:
            if station in self.STOPPED:
                continue
            self.assertEqual(run["exit_codes"].get(station), 0, f"{station}: run.json exit_codes {run['exit_codes']}")

    def test_clean_shutdown(self):
        """Every station not stopped on purpose logs its final 'stopped' line as its last line."""
        for station in lh.STATIONS:
            if station in self.STOPPED:
                continue
            lines = [line for line in self.run_.log(station).splitlines() if line.strip()]
            self.assertTrue(lines, f"{station}.log is empty")
            self.assertIn(f"{station} '{station}': stopped", lines[-1],
                          f"{station}.log does not end with its stopped line:\n" + "\n".join(lines[-5:]))

    def test_no_processes_left(self):
        self.assertEqual(self.run_.leftover, [], "processes of this run still alive after the launcher ended")

    def test_no_shared_memory_left(self):
        ours = {n for n, owner in self.run_.new_shm.items() if owner == "ours"}
        unknown = [n for n, owner in self.run_.new_shm.items() if owner == "unknown"]
        if unknown:
            print(f"note: new /dev/shm files not attributable to a run: {unknown}", file=sys.stderr)
        if self.STOPPED:
            # A station killed on purpose (SIGKILL) cannot remove its files, nor release the port
            # files it had opened: those are expected, and removed here. Anything else is a leak.
            killed = self.run_.files_of(self.STOPPED)
            removed = self.run_.remove_files_of(self.STOPPED)
            print(f"note: removed {len(removed)} /dev/shm files left by the killed {self.STOPPED}", file=sys.stderr)
            ours -= killed
        self.assertEqual(sorted(ours), [], f"/dev/shm files of this run left after it ended\n{self.info()}")

    def test_no_lost_master_samples(self):
        """Seq gaps in the recorded master stream: the recorder (and so DDS on one host) lost samples."""
        master = self.run_.table("master_joint_state.csv", {"t_ns": lh.INT, "seq": lh.INT})
        self.assertGreater(len(master), 100, self.info())
        seq, first = np.unique(master["seq"], return_index=True)
        t_ns = master["t_ns"][first]
        gaps = np.nonzero(np.diff(seq) != 1)[0]
        if len(gaps):
            # Evidence for the report: how long each hole is, and whether the mapper got the
            # samples the recorder missed (their commands were recorded): then the loss is the
            # recorder's, not the master's.
            command_sources = set(self.run_.commands()["source_t_ns"].tolist())
            lines = []
            for g in gaps[:10]:
                inside = [t for t in command_sources if t_ns[g] < t < t_ns[g + 1]]
                lines.append(f"seq {seq[g]} -> {seq[g + 1]} ({seq[g + 1] - seq[g] - 1} missing, "
                             f"{(t_ns[g + 1] - t_ns[g]) * 1e-6:.0f} ms), commands recorded for "
                             f"{len(inside)} of the missing source times")
            self.fail(f"{int(np.sum(np.diff(seq) - 1))} master samples missing from the recording "
                      f"({len(seq)} recorded):\n  " + "\n  ".join(lines))
        self.assertEqual(len(seq), len(master), "duplicate master samples")
        self.assertEqual(self.summary()["counts"]["master_lost"], 0)

    def test_latency_sanity(self):
        latency = self.summary()["latency"]
        self.assertTrue(latency["available"], self.info())
        self.assertLess(latency["p99_ms"], LATENCY_P99_BOUND_MS, latency)
        self.assertGreater(latency["min_ms"], 0.0, "a slave sample older than its master source: clocks or fields mixed up")


class TrackingCase(RunCase):
    """The slave EE path is the master EE path scaled by C and carried through the index rotation."""

    SEGMENTS = 1
    CLUTCHES = 0

    def anchors(self):
        if not hasattr(type(self), "anchors_"):
            type(self).anchors_ = lh.Anchors(self.run_.commands(), MasterPath(self.run_.master_ee()),
                                             self.SCALE, self.R)
        return type(self).anchors_

    def test_mapping_path_error_from_report(self):
        mapping = self.summary()["mapping_path"]
        self.assertTrue(mapping["available"], self.info())
        # The report restarts the check where the mapper re-anchored after a master stream gap.
        self.assertEqual(mapping["segments_evaluated"], self.SEGMENTS + mapping.get("stream_gap_splits", 0))
        self.assertAlmostEqual(mapping["scale_translation"], self.SCALE, places=12)
        np.testing.assert_allclose(np.array(mapping["slave_base_R_master_base"]), self.R, atol=1e-9)
        self.assertLess(mapping["lag_free_max_m"], LAG_FREE_BOUND_M, mapping)
        self.assertLess(mapping["max_m"], LAGGED_BOUND_M, mapping)

    def test_commands_are_the_mapped_master(self):
        """Across DDS: every engaged command's target moves by exactly C R times the master EE's
        motion between their source samples (eq 4.3), except at re-anchors, which shift the path by
        at most the slave's lag (the mapper anchors at the slave's EE)."""
        a = self.anchors()
        self.assertGreater(len(a.source), 100, self.info())
        self.assertLess(a.largest_continuous_step_m, 1e-5, "a command target left the mapped master path")
        clutches = sum(a.after_clutch)
        self.assertEqual(clutches, self.CLUTCHES, "re-anchors after a clutch")
        for row in a.reanchor_rows:
            self.assertLess(np.linalg.norm(a.offsets[row]), LAGGED_BOUND_M,
                            f"re-anchor at source {a.source[row]} shifted the path by {a.offsets[row]}")
        stalls = len(a.reanchor_rows) - clutches
        if stalls:
            print(f"note: {stalls} re-anchor(s) after a master stream gap longer than the mapper's "
                  f"master_timeout_s (machine stalls): offsets {a.offsets[a.reanchor_rows].tolist()}", file=sys.stderr)

    def test_total_displacement(self):
        """Straight from the CSVs: slave start-to-end displacement = C R (master start-to-end),
        plus the shifts of the re-anchors (test_commands_are_the_mapped_master)."""
        mt, mp = lh.sorted_xyz(self.run_.master_ee())
        st, sp = lh.sorted_xyz(self.run_.slave_ee())
        extent = float(np.max(np.linalg.norm(mp - mp[0], axis=1)))
        self.assertGreater(extent, 0.05, "the master hardly moved: the test would be vacuous")
        a = self.anchors()
        expected = self.SCALE * self.R @ (mp[-1] - mp[0]) + a.cumulative[-1]
        error = (sp[-1] - sp[0]) - expected
        self.assertLess(np.linalg.norm(error), FINAL_BOUND_M,
                        f"slave moved {sp[-1] - sp[0]}, expected {expected} (master {mp[-1] - mp[0]})")

    def test_path_is_delayed_copy(self):
        """Independent of the report: the slave displacement over time is the displacement the
        commands promise, shifted by one lag L; the best L is positive and below 200 ms, and after
        the shift the residual is within the lag-free bound."""
        a = self.anchors()
        st, sp = lh.sorted_xyz(self.run_.slave_ee())
        inside = (st >= a.source[0]) & (st <= a.source[-1])
        st, sp = st[inside], sp[inside]
        slave_move = sp - sp[0]
        best = None
        for lag_ms in range(0, 201, 2):
            shifted = np.clip(st - lag_ms * 1_000_000, a.source[0], a.source[-1])
            worst = float(np.max(np.linalg.norm(slave_move - a.expected_displacement(shifted), axis=1)))
            if best is None or worst < best[1]:
                best = (lag_ms, worst)
        lag_ms, worst = best
        print(f"note: best lag {lag_ms} ms, residual {worst * 1e3:.2f} mm", file=sys.stderr)
        self.assertGreater(lag_ms, 0, "the slave leads the master: time stamps or mapping wrong")
        self.assertLess(lag_ms, 200, "no lag up to 200 ms explains the slave path")
        self.assertLess(worst, LAG_FREE_BOUND_M, f"best lag {lag_ms} ms leaves {worst * 1e3:.2f} mm")


TrackingJvlcPlusZ = lh.case_class("TrackingJvlcPlusZ", TrackingCase, NAME="tracking_jvlc_plus_z",
                                  SCENARIO="config/scenarios/jvlc_plus_z.yaml")
TrackingDemo = lh.case_class("TrackingDemo", TrackingCase, NAME="tracking_demo", SCENARIO="config/scenarios/demo.yaml")
TrackingTitanDlsXz = lh.case_class("TrackingTitanDlsXz", TrackingCase, NAME="tracking_titan_dls_xz",
                                   SCENARIO="config/scenarios/titan_dls_xz.yaml")


class ScaledRotated(TrackingCase):
    """Deployment with C = 0.5 and the master base turned 90 deg about z in the slave base
    (tests/integration/data/local_scaled_rotated.yaml): master -X maps to slave -Y at half the
    length, master Z to slave Z at half the length."""

    NAME = "scaled_rotated"
    SCENARIO = "config/scenarios/titan_dls_xz.yaml"
    DEPLOYMENT = os.path.join(DATA, "local_scaled_rotated.yaml")
    SCALE = 0.5
    INDEX_YAW_DEG = 90.0

    def test_run_json_mapping(self):
        run = self.run_.run_json()
        self.assertEqual(run["scale_translation"], 0.5)
        np.testing.assert_allclose(np.array(run["slave_base_R_master_base"]), rot_z(90.0), atol=1e-12)

    def test_axes(self):
        """Master -X (and +Z) at 4 cm/s: the slave moves along -Y (and +Z) by half, not along X."""
        mt, mp = lh.sorted_xyz(self.run_.master_ee())
        st, sp = lh.sorted_xyz(self.run_.slave_ee())
        m, s = mp[-1] - mp[0], sp[-1] - sp[0]
        self.assertLess(m[0], -0.1, m)  # the scenario: -X 0.2 m
        self.assertAlmostEqual(s[1], 0.5 * m[0], delta=FINAL_BOUND_M)
        self.assertAlmostEqual(s[0], -0.5 * m[1], delta=FINAL_BOUND_M)
        self.assertAlmostEqual(s[2], 0.5 * m[2], delta=FINAL_BOUND_M)


class JvlcPlusX(RunCase):
    NAME = "jvlc_plus_x"
    SCENARIO = "config/scenarios/jvlc_plus_x.yaml"

    def test_joint_four_stays_in_sphere(self):
        master = self.run_.master_ee()
        order = np.argsort(master["t_ns"], kind="stable")
        joint4 = master.stack(["joint4_x", "joint4_y", "joint4_z"])[order]
        distance = np.linalg.norm(joint4 - joint4[0], axis=1)
        self.assertGreater(float(np.max(distance)), 0.05, "joint four hardly moved: the test would be vacuous")
        self.assertLess(float(np.max(distance)), JVLC_RADIUS_M + JVLC_TOLERANCE_M,
                        f"joint four left its sphere: max distance {np.max(distance):.4f} m")

    def test_sim_and_recording_agree(self):
        """The sim driver's own joint-four distance (master_desired.csv) and the one from the
        recorded joint states agree: the constraint the master enforced is the one recorded."""
        desired = self.run_.table("master_desired.csv", {"t_ns": lh.INT, "joint_four_distance_m": lh.FLOAT})
        master = self.run_.master_ee()
        joint4 = master.stack(["joint4_x", "joint4_y", "joint4_z"])
        order = np.argsort(master["t_ns"], kind="stable")
        recorded = dict(zip(master["t_ns"][order], np.linalg.norm(joint4[order] - joint4[order][0], axis=1)))
        matched = [(recorded[t], d) for t, d in zip(desired["t_ns"], desired["joint_four_distance_m"]) if t in recorded]
        self.assertGreater(len(matched), 100, "master_desired.csv and master_ee.csv share no sample times")
        worst = max(abs(a - b) for a, b in matched)
        self.assertLess(worst, 1e-6, "joint-four distance of the sim differs from the recorded FK")
        summary = self.summary()["constraints"]["joint_volume"]
        self.assertTrue(summary["available"])
        self.assertLessEqual(summary["exceeded_by"] or 0.0, JVLC_TOLERANCE_M, summary)


class Clutch(RunCase):
    """demo.yaml, disengaged at 2 s and engaged again at 3.5 s (the master keeps moving)."""

    NAME = "clutch"
    SCENARIO = "config/scenarios/demo.yaml"
    EVENTS = ("2=disengage", "3.5=engage")

    def test_slave_still_while_disengaged(self):
        t_off, t_on = self.event_ns("2=disengage"), self.event_ns("3.5=engage")
        st, sp = lh.sorted_xyz(self.run_.slave_ee())
        window = (st >= t_off + int(SETTLE_S * 1e9)) & (st <= t_on)
        self.assertGreater(np.sum(window), 50, "too few slave samples while disengaged")
        spread = np.linalg.norm(sp[window] - sp[window][0], axis=1)
        self.assertLess(float(np.max(spread)), 0.0005, "the slave moved while disengaged")
        mt, mp = lh.sorted_xyz(self.run_.master_ee())
        master_window = (mt >= t_off) & (mt <= t_on)
        master_move = np.linalg.norm(mp[master_window][-1] - mp[master_window][0])
        self.assertGreater(master_move, 0.02, "the master did not move while disengaged: the test is vacuous")

    def test_no_jump(self):
        slave = self.run_.slave_ee()
        order = np.lexsort((slave["seq"], slave["t_ns"]))
        sp = slave.stack(["x", "y", "z"])[order]
        seq = slave["seq"][order]
        cycles = np.maximum(np.diff(seq), 1)  # a sample the recorder missed merges two cycles
        steps = np.linalg.norm(np.diff(sp, axis=0), axis=1) / cycles
        worst = int(np.argmax(steps))
        self.assertLess(float(steps[worst]), MAX_STEP_M, f"slave EE step of {steps[worst] * 1e3:.2f} mm at seq {seq[worst + 1]}")

    def test_follows_after_reengage(self):
        """The mapper re-anchors once after the clutch, at the slave's EE (no jump); from then on the
        slave displacement = C R (master displacement) since the re-engage; over the whole run the
        slave moved the master's motion minus the clutched-out motion (and minus the lag it kept
        when it stopped at the disengage)."""
        a = lh.Anchors(self.run_.commands(), MasterPath(self.run_.master_ee()), 1.0, np.eye(3))
        self.assertEqual(sum(a.after_clutch), 1, "expected one re-anchor after the clutch")
        self.assertLess(a.largest_continuous_step_m, 1e-5, "a command target left the mapped master path")
        row = a.reanchor_rows[a.after_clutch.index(True)]
        first_target = a.targets[row]
        st, sp = lh.sorted_xyz(self.run_.slave_ee())
        t_on = self.event_ns("3.5=engage")
        hold = sp[np.searchsorted(st, t_on) - 1]
        # Clutched out, the slave stops at its set-point, which trails the last engaged target by
        # the slave's lag (IK and velocity limits): it keeps that lag, bounded like the lag itself.
        self.assertLess(np.linalg.norm(a.targets[row - 1] - hold), LAGGED_BOUND_M, "the slave held far from its last target")
        # The mapper anchors at the slave's EE: the first target after the re-engage is where the
        # slave holds (the slave's max_resume_jump_m, 5 mm, would refuse anything else; the arm has
        # settled for 1.5 s, so the anchor is within 0.5 mm).
        self.assertLess(np.linalg.norm(first_target - hold), 0.0005, f"re-anchored at {first_target}, slave at {hold}")
        path = MasterPath(self.run_.master_ee())
        mt, mp = lh.sorted_xyz(self.run_.master_ee())
        master_since = mp[-1] - path.at([a.source[row]])[0]
        self.assertGreater(np.linalg.norm(master_since), 0.05, "the master hardly moved after the re-engage")
        stalls = [r for r, c in zip(a.reanchor_rows, a.after_clutch) if not c and r > row]
        np.testing.assert_allclose(sp[-1] - hold, master_since + sum((a.offsets[r] for r in stalls), np.zeros(3)),
                                   atol=FINAL_BOUND_M,
                                   err_msg="after the re-engage the slave does not follow the master's motion")
        np.testing.assert_allclose(sp[-1] - sp[0], (mp[-1] - mp[0]) + a.cumulative[-1], atol=FINAL_BOUND_M,
                                   err_msg="slave displacement != master displacement minus the clutched-out "
                                   "motion and the lag kept at the disengage")
        summary = self.summary()
        self.assertEqual(summary["counts"]["engaged_segments"], 2)
        self.assertLess(summary["mapping_path"]["lag_free_max_m"], LAG_FREE_BOUND_M)


class Timeout(RunCase):
    """demo.yaml with the mapper killed at 3 s and not restarted: the slave holds."""

    NAME = "timeout"
    SCENARIO = "config/scenarios/demo.yaml"
    EVENTS = ("3=kill:mapper",)
    STOPPED = ("mapper",)
    COMMAND_TIMEOUT_S = 0.25  # local.yaml slave_station.command_timeout_s

    def test_mapper_was_killed(self):
        self.assertEqual(self.run_.run_json()["exit_codes"]["mapper"], 128 + 9)

    def test_slave_holds(self):
        t_kill = self.event_ns("3=kill:mapper")
        status = self.run_.status()
        slave_rows = [(t, s, m) for t, n, s, m in zip(status["t_ns"], status["station"], status["state"],
                                                      status["message"]) if n == "slave"]
        slave_rows.sort()
        before = [s for t, s, _ in slave_rows if t < t_kill]
        after = [(t, s, m) for t, s, m in slave_rows if t >= t_kill]
        self.assertIn("engaged", before, "the slave never engaged before the kill")
        self.assertEqual(before[-1], "engaged", f"slave state {before[-1]!r} just before the kill")
        holding = [t for t, s, _ in after if s == "holding"]
        self.assertTrue(holding, f"no 'holding' state after the kill: {sorted(set(s for _, s, _ in after))}")
        self.assertEqual(after[-1][1], "holding", "the slave left 'holding' with the mapper gone")
        # The slave's timeout counts from the last command it got (at most one mapper poll before
        # the kill); its status is forced out on the state change. Margin: 0.25 s of late cycles.
        self.assertLess((holding[0] - t_kill) * 1e-9, self.COMMAND_TIMEOUT_S + 0.25)
        # EE stops moving: from timeout + settling on, within 0.1 mm.
        st, sp = lh.sorted_xyz(self.run_.slave_ee())
        window = st >= t_kill + int((self.COMMAND_TIMEOUT_S + SETTLE_S) * 1e9)
        self.assertGreater(np.sum(window), 100, "too few slave samples after the kill")
        spread = np.linalg.norm(sp[window] - sp[window][0], axis=1)
        self.assertLess(float(np.max(spread)), 0.0001, "the slave EE kept moving after the command timeout")
        mt, mp = lh.sorted_xyz(self.run_.master_ee())
        after_kill = mt >= t_kill
        self.assertGreater(np.linalg.norm(mp[after_kill][-1] - mp[after_kill][0]), 0.05,
                           "the master did not move after the kill: the test is vacuous")


class RestartCase(RunCase):
    """A station killed with SIGKILL mid-run and started again: the others keep running, the slave
    never jumps, and the system is back in teleoperation afterwards.

    docs/restart_recovery.md "Open": on the secured deployment the DDS Security matching of a
    restarted participant sometimes does not complete within the run (5 of 150 restarts of the
    benchmark), in either direction. A run in which one of the restarted station's streams never
    reached its peer (a Status counter of HEARD_BY did not grow after the restart) is run once more,
    and says so on stderr; the properties are judged on that run. Any other failure is judged as it
    is."""

    RESTARTED = None
    BACK_AFTER = None  # the event after which the slave must be engaged again
    # (station, status.csv column) pairs, one per stream to or from the restarted station: each
    # counts that stream's samples at its reader. A counter of the restarted station itself starts
    # again from 0 (a new process): it is heard once it counts anything. The console's operator
    # commands are counted by the station's acknowledgement (command_sequence: 0 until it has
    # acknowledged one since its start).
    HEARD_BY = ()

    @classmethod
    def setUpClass(cls):
        super().setUpClass()
        unheard = cls.streams_not_heard(cls.run_)
        if unheard:
            print(f"[test] {cls.NAME}: after the restart of {cls.RESTARTED}, {', '.join(unheard)} did not grow "
                  "(the DDS Security matching did not complete, docs/restart_recovery.md \"Open\"); running once more",
                  file=sys.stderr)
            cls.run_ = cls.launch()

    @classmethod
    def streams_not_heard(cls, run):
        """The HEARD_BY counters, as "station's column", that did not grow after the restart."""
        start = next((e for e in cls.EVENTS if e.endswith(f"=start:{cls.RESTARTED}")), None)
        events = {e["event"]: int(e["wall_ns"]) for e in run.run_json().get("events", [])}
        if start is None or start not in events:
            return []  # nothing to judge: the tests say what is wrong
        columns = {"t_ns": lh.INT, "station": lh.STR, **{column: lh.FLOAT for _, column in cls.HEARD_BY}}
        status = run.table("status.csv", columns, allow_nonfinite=True)
        unheard = []
        for peer, column in cls.HEARD_BY:
            rows = sorted((int(t), float(v)) for t, n, v in zip(status["t_ns"], status["station"], status[column])
                          if n == peer)
            before = [v for t, v in rows if t < events[start]]
            after = [v for t, v in rows if t >= events[start]]
            floor = 0.0 if peer == cls.RESTARTED or not before else before[-1]
            if not after or max(after) <= floor:
                unheard.append(f"{peer}'s '{column}'")
        return unheard

    def slave_states_after(self, event):
        t0 = self.event_ns(event)
        status = self.run_.status()
        rows = sorted((t, st) for t, n, st in zip(status["t_ns"], status["station"], status["state"])
                      if n == "slave" and t >= t0)
        return [st for _, st in rows]

    def test_restarted_station_ran(self):
        log = self.run_.log(self.RESTARTED)
        self.assertGreaterEqual(log.count(f"{self.RESTARTED} '{self.RESTARTED}': "), 2, "the station did not start twice")

    def test_back_in_teleoperation(self):
        states = self.slave_states_after(self.BACK_AFTER)
        self.assertIn("engaged", states, f"the slave never engaged again after {self.BACK_AFTER}: {sorted(set(states))}")

    def test_no_jump(self):
        # Same bound as the clutch: no slave EE step larger than the velocity limits and a 5 cm/s
        # master allow in one 10 ms cycle, across the kill, the hold and the restart.
        slave = self.run_.slave_ee()
        order = np.lexsort((slave["seq"], slave["t_ns"]))
        sp = slave.stack(["x", "y", "z"])[order]
        seq = slave["seq"][order]
        # Judged within each slave process's life: a restarted sim slave starts at its initial pose
        # (a hardware driver would read where the arm is), and counts its seq from 1 again.
        worst = 0.0
        for idx in np.split(np.arange(len(seq)), np.where(np.diff(seq) <= 0)[0] + 1):
            if len(idx) > 1:
                steps = np.linalg.norm(np.diff(sp[idx], axis=0), axis=1) / np.maximum(np.diff(seq[idx]), 1)
                worst = max(worst, float(np.max(steps)))
        self.assertLess(worst, MAX_STEP_M, f"slave EE step of {worst * 1e3:.2f} mm")


class MapperRestart(RestartCase):
    """demo.yaml, mapper killed at 3 s and started again at 4.5 s: the slave holds meanwhile; the
    new mapper, which missed the operator's ENGAGE, engages from the slave's holding state and
    re-anchors at the current master and slave poses."""

    NAME = "mapper_restart"
    SCENARIO = "config/scenarios/demo.yaml"
    EVENTS = ("3=kill:mapper", "4.5=start:mapper")
    RESTARTED = "mapper"
    HEARD_BY = (("slave", "received"), ("mapper", "feedback"), ("mapper", "received"))
    BACK_AFTER = "4.5=start:mapper"


class MasterRestart(RestartCase):
    """demo.yaml, master station killed at 3 s and started again at 4 s, then an ENGAGE at 6 s
    (time for the new process to start and be discovered) starts its (sim) trajectory again: the mapper sees the stream restart and re-anchors, the slave
    holds while the master is away and follows again without a jump."""

    NAME = "master_restart"
    SCENARIO = "config/scenarios/demo.yaml"
    EVENTS = ("3=kill:master", "4=start:master", "6=engage")
    RESTARTED = "master"
    HEARD_BY = (("mapper", "received"), ("master", "command_sequence"))
    BACK_AFTER = "6=engage"

    def test_no_lost_master_samples(self):
        """The restarted master counts its seq from 1 again: no gaps within each of its two lives."""
        master = self.run_.table("master_joint_state.csv", {"t_ns": lh.INT, "seq": lh.INT})
        order = np.argsort(master["t_ns"], kind="stable")
        seq = master["seq"][order]
        lives = np.split(seq, np.where(np.diff(seq) <= 0)[0] + 1)
        self.assertEqual(len(lives), 2, f"expected two master lives, seq restarts at {np.where(np.diff(seq) <= 0)[0]}")
        for life in lives:
            np.testing.assert_array_equal(np.diff(life), 1, err_msg="master samples missing from the recording")


class SlaveRestart(RestartCase):
    """demo.yaml, slave station killed at 3 s and started again at 4 s: it starts idle (held at its
    initial pose) and waits; the operator's ENGAGE at 6 s (time for the new process to start and
    be discovered) arms it, the mapper re-anchors at its EE
    and it follows again without a jump."""

    NAME = "slave_restart"
    SCENARIO = "config/scenarios/demo.yaml"
    EVENTS = ("3=kill:slave", "4=start:slave", "6=engage")
    RESTARTED = "slave"
    HEARD_BY = (("mapper", "feedback"), ("slave", "received"), ("slave", "command_sequence"))
    BACK_AFTER = "6=engage"

    def test_restarted_slave_waits_for_engage(self):
        t_start, t_engage = self.event_ns("4=start:slave"), self.event_ns("6=engage")
        status = self.run_.status()
        states = [st for t, n, st in zip(status["t_ns"], status["station"], status["state"])
                  if n == "slave" and t_start <= t < t_engage]
        if not states:
            # Rediscovering a restarted participant can take seconds (seen in CI); then its
            # reports before the engage never reach the recorder. The rule itself (a new slave
            # starts idle and ignores commands) is unit-tested in slave_controller_test.cpp.
            self.skipTest("the restarted slave was discovered only after the engage")
        self.assertNotIn("engaged", states, "the restarted slave engaged without an ENGAGE")


class StartupFailure(unittest.TestCase):
    """A station that fails at start-up: the launcher stops the others and exits non-zero naming it."""

    def test_slave_fails_at_startup(self):
        # Only the slave is pointed at a PKI that does not exist (its credentials are checked when
        # its participant is made): master and mapper start normally, the slave exits 1.
        run = lh.LaunchRun("startup_failure_slave", "config/scenarios/demo.yaml", domain_id(),
                           extra_args=["--station-env", "slave=TELEOP_PKI_DIR=/nonexistent/teleop-pki"],
                           timeout_s=60.0).run()
        info = run.describe()
        self.assertFalse(run.timed_out, info)
        self.assertNotEqual(run.returncode, 0, info)
        self.assertIn("slave failed to start", run.stderr, info)
        self.assertIn("/nonexistent/teleop-pki", run.stderr,
                      "the launcher's message does not carry the slave's error\n" + info)
        codes = run.run_json()["exit_codes"]
        self.assertEqual(codes.get("slave"), 1, codes)
        self.assertEqual(run.run_json()["result"], "failed")
        for station in ("master", "mapper"):
            self.assertEqual(codes.get(station), 0, f"{station} was not stopped cleanly: {codes}")
            lines = [line for line in run.log(station).splitlines() if line.strip()]
            self.assertIn(f"{station} '{station}': stopped", lines[-1], f"{station}.log: {lines[-3:]}")
        self.assertIn("start-up failed", run.log("slave"))
        self.assertEqual(run.leftover, [])
        self.assertEqual([n for n, o in run.new_shm.items() if o == "ours"], [])

    def assert_refused_before_start(self, run, *stderr_texts):
        """The launcher exited non-zero, naming each of stderr_texts, and started no station."""
        info = run.describe()
        self.assertFalse(run.timed_out, info)
        self.assertNotEqual(run.returncode, 0, info)
        for text in stderr_texts:
            self.assertIn(text, run.stderr, info)
        self.assertEqual(run.leftover, [])
        self.assertEqual(run.station_pids, {s: set() for s in lh.STATIONS}, "a station was started")

    def test_bad_scenario_refused_before_start(self):
        # A scenario's slave_ik is parsed with the scenario (common/config), so the launcher refuses
        # an invalid one (damping < 0) with file, line and key before it starts anything.
        run = lh.LaunchRun("startup_failure_scenario", os.path.join(DATA, "bad_slave_ik_scenario.yaml"),
                           domain_id(), timeout_s=30.0).run()
        self.assert_refused_before_start(run, "bad_slave_ik_scenario.yaml", "slave_ik.damping")

    def test_bad_deployment_refused_before_start(self):
        # The launcher validates the deployment itself (loadDeployment) before starting anything:
        # a bad slave value is reported with file, line and key, and no station runs.
        run = lh.LaunchRun("startup_failure_deployment", "config/scenarios/demo.yaml", domain_id(),
                           deployment=os.path.join(DATA, "local_bad_slave.yaml"), timeout_s=30.0).run()
        self.assert_refused_before_start(run, "local_bad_slave.yaml", "rate_hz")
        self.assertEqual([n for n, o in run.new_shm.items() if o == "ours"], [], run.describe())


if __name__ == "__main__":
    lh.unittest_main()
