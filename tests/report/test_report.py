#!/usr/bin/python3
"""Tests of teleop-report (tools/report, docs/report.md) on synthetic recordings whose errors are
known by construction (tests/report/synthetic_recording.py).

Run: /usr/bin/python3 tests/report/test_report.py   (or -m unittest from tests/report)
Set TELEOP_REPORT_EXE to also run the installed wrapper (build/bin/teleop-report).
"""
import json
import math
import os
import shutil
import subprocess
import sys
import tempfile
import unittest

import numpy as np

HERE = os.path.dirname(os.path.realpath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))
SCRIPT = os.path.join(ROOT, "tools", "report", "teleop_report.py")
sys.path.insert(0, HERE)
sys.path.insert(0, os.path.join(ROOT, "tools", "report"))

import synthetic_recording as syn  # noqa: E402
from recording_report.analysis import analyse, point_to_polyline_distance, seq_stats  # noqa: E402
from recording_report.csv_table import RecordingError  # noqa: E402
from recording_report.percentile import percentile  # noqa: E402
from recording_report.recording import load_recording  # noqa: E402

DT_S = syn.DT_NS * 1e-9


def run_cli(*args, exe=None):
    command = [exe] if exe else ["/usr/bin/python3", SCRIPT]
    done = subprocess.run(command + list(args), capture_output=True, text=True, timeout=300)
    return done.returncode, done.stdout, done.stderr


def rms(values):
    values = list(values)
    return math.sqrt(sum(v * v for v in values) / len(values))


class Folder(unittest.TestCase):
    def setUp(self):
        self.tmp = tempfile.mkdtemp(prefix="teleop_report_test_")
        self.dir = os.path.join(self.tmp, "run")

    def tearDown(self):
        shutil.rmtree(self.tmp, ignore_errors=True)

    def rewrite_line(self, name, line_number, edit):
        path = os.path.join(self.dir, name)
        with open(path) as stream:
            lines = stream.read().split("\n")
        lines[line_number - 1] = edit(lines[line_number - 1])
        with open(path, "w") as stream:
            stream.write("\n".join(lines))

    def set_field(self, name, line_number, column, value):
        """Writes `value` over the field of index `column` in line line_number of CSV file `name`."""
        self.rewrite_line(name, line_number, lambda line: ",".join(
            value if i == column else f for i, f in enumerate(line.split(","))))

    def read_run_json(self):
        with open(os.path.join(self.dir, "run.json")) as stream:
            return json.load(stream)

    def write_run_json(self, run):
        with open(os.path.join(self.dir, "run.json"), "w") as stream:
            json.dump(run, stream)


class KnownErrors(Folder):
    """Every figure of merit against values computed from the model, not from the report."""

    def setUp(self):
        super().setUp()
        self.m = syn.write(self.dir)
        self.s = analyse(load_recording(self.dir)).summary

    def test_master_tracking_closed_form(self):
        d = syn.MASTER_ERR_M
        t = self.s["master_tracking"]
        self.assertTrue(t["available"])
        self.assertEqual(t["samples"], syn.N)
        self.assertAlmostEqual(t["max_m"], 2 * d, places=12)
        # Half the samples have |e| = d, half 2d (the switch is at sample 200 of 400).
        self.assertAlmostEqual(t["rms_m"], d * math.sqrt(2.5), places=12)
        np.testing.assert_allclose(t["max_abs_axis_m"], [d, 2 * d, 0.0], atol=1e-12)
        np.testing.assert_allclose(t["rms_axis_m"], [d * math.sqrt(0.5), 2 * d * math.sqrt(0.5), 0],
                                   atol=1e-12)

    def test_slave_tracking_lag_and_bump(self):
        m = self.m
        followed = [j for j in range(syn.N) if m.followed[j] is not None]
        errors = [np.linalg.norm(m.slave[j] - m.target[m.followed[j]]) for j in followed]
        t = self.s["slave_tracking"]
        self.assertEqual(t["samples"], len(followed))
        self.assertEqual(t["unmatched_samples"], syn.N - len(followed))
        self.assertEqual(t["before_first_command_samples"], syn.N - len(followed))
        self.assertFalse(any("lost by the recorder" in w for w in self.s["warnings"]))
        # During the first line the slave trails by LAG samples and carries the perpendicular bump.
        lag_m = syn.C * np.linalg.norm(syn.V1) * syn.LAG * DT_S
        self.assertAlmostEqual(t["max_m"], math.hypot(lag_m, syn.BUMP_M), places=12)
        self.assertAlmostEqual(max(errors), math.hypot(lag_m, syn.BUMP_M), places=12)
        self.assertAlmostEqual(t["rms_m"], rms(errors), places=12)
        self.assertAlmostEqual(t["orientation_max_rad"], syn.SLAVE_ANGLE_RAD, places=9)
        self.assertAlmostEqual(t["orientation_rms_rad"], syn.SLAVE_ANGLE_RAD, places=9)

    def test_mapping_path_uses_scale_and_index_rotation(self):
        m = self.m
        mp = self.s["mapping_path"]
        self.assertEqual(mp["segments_evaluated"], 2)
        expected = []
        for first, last in (syn.ENGAGE1, syn.ENGAGE2):
            # Start of a segment: the slave sample published just before the engaging command
            # (sample j at t_j + 2 ms, command k at t_k + 0.5 ms), the master at that command.
            ref = first - 1
            js = [j for j in range(syn.N) if m.followed[j] is not None and first <= m.followed[j] <= last]
            for j in js:
                master_d = m.p_m[m.followed[j]] - m.p_m[first]
                expected.append(np.linalg.norm(m.slave[j] - m.slave[ref] - syn.C * syn.R @ master_d))
        self.assertEqual(mp["samples"], len(expected))
        self.assertAlmostEqual(mp["max_m"], max(expected), places=12)
        self.assertAlmostEqual(mp["rms_m"], rms(expected), places=12)
        lag_m = syn.C * np.linalg.norm(syn.V1) * syn.LAG * DT_S
        self.assertAlmostEqual(mp["max_m"], math.hypot(lag_m, syn.BUMP_M), places=12)
        # Lag-free: the slave is on the mapped path except for the bump, perpendicular to it.
        n_bump = syn.BUMP[1] - syn.BUMP[0]
        self.assertAlmostEqual(mp["lag_free_max_m"], syn.BUMP_M, places=12)
        self.assertAlmostEqual(mp["lag_free_rms_m"], syn.BUMP_M * math.sqrt(n_bump / len(expected)),
                               places=12)

    def test_constraints(self):
        c = self.s["constraints"]
        self.assertEqual(c["active"], "joint_volume")
        jv = c["joint_volume"]
        self.assertEqual(jv["source"], "master_desired.csv")
        self.assertAlmostEqual(jv["max_value"], 0.1530, places=12)
        self.assertAlmostEqual(jv["min_value"], 0.0, places=12)
        self.assertTrue(jv["exceeded"])
        self.assertAlmostEqual(jv["exceeded_by"], 0.1530 - 0.1524, places=12)
        ob = c["obstacle"]  # a lower bound that starts violated (the obstacle scenario's case)
        self.assertFalse(ob["initially_satisfied"])
        self.assertAlmostEqual(ob["exceeded_by"], 0.2032 - 0.159, places=12)
        self.assertAlmostEqual(ob["exceeded_after_feasible_by"], 0.2032 - 0.2020, places=12)
        jl = c["joint_limit"]
        self.assertAlmostEqual(jl["threshold"], math.radians(-30.0), places=12)
        self.assertAlmostEqual(jl["exceeded_by"], math.radians(0.5), places=12)
        self.assertTrue(jl["initially_satisfied"])

    def test_latency_and_counts(self):
        values_ms = [self.m.e2e_ns[j] * 1e-6 for j in self.m.latency_rows]
        lat = self.s["latency"]
        self.assertEqual(lat["samples"], len(values_ms))
        self.assertAlmostEqual(lat["p50_ms"], percentile(values_ms, 0.50), places=9)
        self.assertAlmostEqual(lat["p99_ms"], percentile(values_ms, 0.99), places=9)
        self.assertAlmostEqual(lat["max_ms"], max(values_ms), places=9)
        c = self.s["counts"]
        self.assertEqual(c["master_samples"], syn.N - len(syn.LOST_MASTER))
        self.assertEqual(c["master_lost"], len(syn.LOST_MASTER))
        self.assertEqual(c["slave_samples"], syn.N - len(syn.LOST_SLAVE))
        self.assertEqual(c["slave_lost"], len(syn.LOST_SLAVE))
        self.assertEqual(c["commands"], syn.N)
        self.assertEqual(c["commands_lost"], 0)
        self.assertEqual(c["engaged_commands"], sum(1 for k in range(syn.N) if syn.engaged(k)))
        self.assertEqual(c["engaged_segments"], 2)
        self.assertEqual(self.s["engaged_segments"], 2)
        self.assertEqual(c["status_samples"], 2)

    def test_scenario_facts(self):
        self.assertEqual(self.s["scenario"]["name"], "synthetic_line")
        self.assertEqual(self.s["scenario"]["seed_reference"], "6.1.3, Fig 6.15-6.19")
        self.assertEqual(self.s["engage_ns"], self.m.t_ns[syn.ENGAGE1[0]])
        self.assertFalse(any("run.json does not give" in w for w in self.s["warnings"]))


class RunJsonLayouts(Folder):
    def test_nested_layout_reads_the_same(self):
        m = syn.write(self.dir)
        flat = analyse(load_recording(self.dir)).summary
        run = self.read_run_json()
        nested = {"scenario": {"name": run["scenario"], "seed_reference": run["seed_reference"],
                               "constraint": "jvlc"},
                  "mapping": {"scale": {"translation": run["scale_translation"], "rotation": 1.0},
                              "slave_base_R_master_base": sum(run["slave_base_R_master_base"], [])},
                  "engage_ns": 0, "events": [{"t_ns": m.t_ns[100], "kind": "clutch"}]}
        self.write_run_json(nested)
        s = analyse(load_recording(self.dir)).summary
        self.assertEqual(s["mapping_path"], flat["mapping_path"])
        self.assertEqual(s["scenario"]["constraint"], "joint_volume")
        self.assertIsNone(s["engage_ns"])  # 0: never engaged

    def test_unknown_constraint_is_an_error(self):
        syn.write(self.dir, run_overrides={"constraint": "magnetic"})
        with self.assertRaisesRegex(RecordingError, "run.json.*magnetic"):
            load_recording(self.dir)

    def test_quoted_status_message(self):
        # RFC 4180, as the recorder writes: quotes doubled inside a quoted field; a backslash is
        # an ordinary character; a quoted station name.
        syn.write(self.dir)
        with open(os.path.join(self.dir, "status.csv"), "a") as stream:
            stream.write('5,"slave",fault,none,nan,nan,0,0,0,0,0,0,"joint 3 ""stuck"", holding \\ C:\\"\n')
        recording = load_recording(self.dir)
        status = recording.table("status.csv")
        self.assertEqual(analyse(recording).summary["counts"]["status_samples"], 3)
        self.assertEqual(status["message"][-1], 'joint 3 "stuck", holding \\ C:\\')
        self.assertEqual(status["station"][-1], "slave")


class RejectedSamples(Folder):
    """A recording holds what crossed DDS, a foreign writer's NaN command too: the report counts
    such rows, leaves them out of the statistics and still succeeds."""

    def test_nan_command_is_counted_and_excluded(self):
        syn.write(self.dir)
        clean = analyse(load_recording(self.dir)).summary
        path = os.path.join(self.dir, "cartesian_command.csv")
        with open(path) as stream:
            lines = stream.readlines()
        fields = lines[6].rstrip("\n").split(",")
        fields[3:6] = ["nan", "nan", "nan"]  # x, y, z of the target
        lines[6] = ",".join(fields) + "\n"
        with open(path, "w") as stream:
            stream.writelines(lines)
        code, _out, err = run_cli(self.dir, "--no-figures", "--quiet")
        self.assertEqual(code, 0, err)
        self.assertNotIn("bad value", err)
        self.assertIn("non-finite", err)
        summary = analyse(load_recording(self.dir)).summary
        self.assertEqual(summary["counts"]["nonfinite_rows_excluded"], {"cartesian_command.csv": 1})
        self.assertEqual(summary["counts"]["commands"], clean["counts"]["commands"] - 1)
        self.assertTrue(math.isfinite(summary["slave_tracking"]["rms_m"]))
        self.assertTrue(any("line(s) 7" in w for w in summary["warnings"]), summary["warnings"])

    def test_infinite_joint_is_counted(self):
        syn.write(self.dir)
        path = os.path.join(self.dir, "slave_joint_state.csv")
        with open(path) as stream:
            lines = stream.readlines()
        fields = lines[3].rstrip("\n").split(",")
        fields[2] = "inf"
        lines[3] = ",".join(fields) + "\n"
        with open(path, "w") as stream:
            stream.writelines(lines)
        summary = analyse(load_recording(self.dir)).summary
        self.assertEqual(summary["counts"]["nonfinite_rows_excluded"], {"slave_joint_state.csv": 1})


class CutRecording(Folder):
    """A launcher killed with SIGKILL leaves files cut mid-row and run.json saying 'running'."""

    def cut(self, name, chars):
        path = os.path.join(self.dir, name)
        with open(path) as stream:
            text = stream.read()
        with open(path, "w") as stream:
            stream.write(text[:len(text) - chars])
        return text.count("\n")

    def test_last_row_cut_short_is_dropped_with_a_warning(self):
        syn.write(self.dir)
        clean = analyse(load_recording(self.dir)).summary
        lines = self.cut("slave_ee.csv", 9)              # mid-number, no newline
        self.cut("cartesian_command.csv", 1)             # only the newline lost
        self.cut("master_joint_state.csv", 25)           # fields missing
        run = self.read_run_json()
        run["result"] = "running"
        self.write_run_json(run)
        code, _out, err = run_cli(self.dir, "--no-figures", "--quiet")
        self.assertEqual(code, 0, err)
        self.assertIn(f"slave_ee.csv: line {lines}: last row cut short", err)
        self.assertIn("running", err)
        summary = analyse(load_recording(self.dir)).summary
        self.assertEqual(summary["counts"]["partial_rows_dropped"],
                         ["cartesian_command.csv", "master_joint_state.csv", "slave_ee.csv"])
        self.assertEqual(summary["counts"]["slave_ee_samples"], clean["counts"]["slave_ee_samples"] - 1)
        self.assertEqual(summary["counts"]["commands"], clean["counts"]["commands"] - 1)

    def test_short_row_inside_the_file_is_still_an_error(self):
        syn.write(self.dir)
        path = os.path.join(self.dir, "slave_ee.csv")
        with open(path) as stream:
            lines = stream.readlines()
        lines[3] = lines[3].rsplit(",", 2)[0] + "\n"
        with open(path, "w") as stream:
            stream.writelines(lines)
        with self.assertRaisesRegex(RecordingError, "slave_ee.csv: line 4"):
            load_recording(self.dir)


class StreamGap(Folder):
    """A master stall inside an engaged segment: the mapper re-anchors from its last target."""

    def test_without_the_timeout_in_run_json_the_declared_default_applies(self):
        # 150 ms of stall: shorter than the declared default master_timeout_s (0.25 s,
        # config/parameters.json), so the mapper did not re-anchor and nothing is split.
        syn.write(self.dir, model=syn.Model(stall=(150, 165)))
        s = analyse(load_recording(self.dir)).summary
        self.assertEqual(s["mapping_path"]["stream_gap_splits"], 0)

    def test_mapping_check_restarts_at_the_reanchor(self):
        # The run's mapper timed out after 0.1 s (run.json says so): the 150 ms stall re-anchored.
        m = syn.write(self.dir, model=syn.Model(stall=(150, 165)), run_overrides={"master_timeout_s": 0.1})
        s = analyse(load_recording(self.dir)).summary
        mp = s["mapping_path"]
        self.assertEqual(mp["stream_gap_splits"], 1)
        self.assertEqual(mp["segments_evaluated"], 3)
        self.assertEqual(s["counts"]["engaged_segments"], 2)
        self.assertEqual(s["counts"]["master_lost"], len(syn.LOST_MASTER))
        self.assertEqual(s["counts"]["commands_lost"], 0)
        self.assertEqual(s["slave_tracking"]["unmatched_samples"], 20)  # before the engage only
        expected = []
        # (first command, last command, start: slave before the engage | the mapper's last target)
        for first, last, start in ((20, 149, m.slave[19]), (165, 220, m.target[149]),
                                   (290, syn.N - 1, m.slave[289])):
            for j in range(syn.N):
                f = m.followed[j]
                if f is not None and first <= f <= last:
                    master_d = m.p_m[f] - m.p_m[first]
                    expected.append(np.linalg.norm(m.slave[j] - start - syn.C * syn.R @ master_d))
        self.assertEqual(mp["samples"], len(expected))
        self.assertAlmostEqual(mp["max_m"], max(expected), places=12)
        self.assertAlmostEqual(mp["rms_m"], rms(expected), places=12)
        # The master motion during the stall (16 samples along V1) never reaches the slave; split
        # there, the slave is still exactly on each piece's mapped path but for the bump.
        n_bump = syn.BUMP[1] - syn.BUMP[0]
        self.assertAlmostEqual(mp["lag_free_max_m"], syn.BUMP_M, places=12)
        self.assertAlmostEqual(mp["lag_free_rms_m"], syn.BUMP_M * math.sqrt(n_bump / len(expected)),
                               places=12)
        self.assertTrue(any("re-anchors" in w for w in s["warnings"]))

    def test_longer_timeout_in_run_json_keeps_one_piece(self):
        syn.write(self.dir, model=syn.Model(stall=(150, 165)), run_overrides={"master_timeout_s": 0.5})
        mp = analyse(load_recording(self.dir)).summary["mapping_path"]
        self.assertEqual(mp["stream_gap_splits"], 0)
        # The stall's motion, never mapped, adds to the lag along the line (the lag-free distance
        # does not see a shift along a straight path, by design).
        lost_m = syn.C * np.linalg.norm(syn.V1) * 16 * DT_S
        lag_m = syn.C * np.linalg.norm(syn.V1) * syn.LAG * DT_S
        self.assertGreater(mp["max_m"], 0.99 * (lost_m + lag_m))


class MappingCheckCanFail(Folder):
    def test_wrong_index_rotation_in_run_json_shows(self):
        syn.write(self.dir, run_overrides={"slave_base_R_master_base": np.eye(3).tolist()})
        mp = analyse(load_recording(self.dir)).summary["mapping_path"]
        self.assertGreater(mp["lag_free_max_m"], 0.002)

    def test_wrong_scale_in_run_json_shows(self):
        syn.write(self.dir, run_overrides={"scale_translation": 1.0})
        mp = analyse(load_recording(self.dir)).summary["mapping_path"]
        # The slave covers C * 7.5 mm of a 7.5 mm master line: the rest is missing.
        self.assertGreater(mp["max_m"], 0.5 * np.linalg.norm(syn.V1) * 150 * DT_S)

    def test_missing_mapping_facts_fall_back_with_a_warning(self):
        syn.write(self.dir)
        run = self.read_run_json()
        del run["scale_translation"], run["slave_base_R_master_base"]
        self.write_run_json(run)
        s = analyse(load_recording(self.dir)).summary
        self.assertEqual(s["mapping_path"]["scale_translation"], 1.0)
        self.assertTrue(any("slave_base_R_master_base" in w for w in s["warnings"]))


class RecorderLosses(Folder):
    def test_commands_the_recorder_lost(self):
        m = syn.write(self.dir)
        path = os.path.join(self.dir, "cartesian_command.csv")
        with open(path) as stream:
            lines = stream.read().splitlines()
        del lines[1 + 100]  # command 100, followed by slave sample 100 only
        with open(path, "w") as stream:
            stream.write("\n".join(lines) + "\n")
        s = analyse(load_recording(self.dir)).summary
        followed = sum(1 for f in m.followed if f is not None)
        self.assertEqual(s["slave_tracking"]["samples"], followed - 1)
        self.assertEqual(s["counts"]["commands_lost"], 1)
        self.assertTrue(any("1 of 400 slave samples follow a command the recording does not hold"
                            in w for w in s["warnings"]))


class OptionalFiles(Folder):
    def test_no_master_desired(self):
        m = syn.write(self.dir, with_desired=False)
        s = analyse(load_recording(self.dir)).summary
        self.assertFalse(s["master_tracking"]["available"])
        self.assertIsNone(s["master_tracking"]["max_m"])
        jv = s["constraints"]["joint_volume"]
        self.assertEqual(jv["source"], "master_ee.csv")
        kept = [k for k in range(syn.N) if k not in syn.LOST_MASTER]
        self.assertAlmostEqual(jv["max_value"], max(m.joint_four[k] for k in kept), places=12)
        self.assertFalse(s["constraints"]["obstacle"]["available"])
        jl = s["constraints"]["joint_limit"]
        self.assertEqual(jl["source"], "master_joint_state.csv")
        self.assertAlmostEqual(jl["min_value"], math.radians(-30.5), places=12)
        self.assertTrue(s["slave_tracking"]["available"])

    def test_empty_or_missing_status(self):
        syn.write(self.dir)
        open(os.path.join(self.dir, "status.csv"), "w").close()
        self.assertEqual(analyse(load_recording(self.dir)).summary["counts"]["status_samples"], 0)
        os.remove(os.path.join(self.dir, "status.csv"))
        self.assertEqual(analyse(load_recording(self.dir)).summary["counts"]["status_samples"], 0)

    def test_constraint_inferred_when_run_json_does_not_name_it(self):
        syn.write(self.dir)
        run = self.read_run_json()
        del run["constraint"]
        self.write_run_json(run)
        c = analyse(load_recording(self.dir)).summary["constraints"]
        self.assertEqual((c["active"], c["active_from"]), ("joint_volume", "master_desired.csv"))

    def test_header_only_files_give_nulls_not_errors(self):
        syn.write(self.dir)
        for name in ("slave_ee.csv", "latency.csv", "slave_joint_state.csv"):
            self.rewrite_line(name, 2, lambda _l: "")
            path = os.path.join(self.dir, name)
            with open(path) as stream:
                header = stream.readline()
            with open(path, "w") as stream:
                stream.write(header)
        s = analyse(load_recording(self.dir)).summary
        self.assertFalse(s["slave_tracking"]["available"])
        self.assertIsNone(s["mapping_path"]["max_m"])
        self.assertIsNone(s["latency"]["p50_ms"])
        self.assertEqual(s["counts"]["slave_samples"], 0)


class BadData(Folder):
    def setUp(self):
        super().setUp()
        syn.write(self.dir)

    def expect_error(self, *needles):
        code, _out, err = run_cli(self.dir, "--no-figures", "--quiet")
        self.assertEqual(code, 1, err)
        for needle in needles:
            self.assertIn(needle, err)
        with self.assertRaises(RecordingError):
            load_recording(self.dir)

    def test_missing_field(self):
        self.rewrite_line("slave_ee.csv", 5, lambda l: l.rsplit(",", 1)[0])
        self.expect_error("slave_ee.csv", "line 5", "9 fields")

    def test_not_a_number(self):
        self.set_field("cartesian_command.csv", 7, 4, "abc")
        self.expect_error("cartesian_command.csv", "line 7", "column 'y'", "'abc'")

    def test_non_finite_run_json_scale(self):
        # Non-finite samples are rejected samples (RejectedSamples); a non-finite fact of the
        # run itself is still an error.
        run = self.read_run_json()
        run["scale_translation"] = float("nan")
        self.write_run_json(run)
        self.expect_error("run.json", "scale translation", "finite")

    def test_fractional_time(self):
        self.set_field("latency.csv", 4, 3, "12.5")
        self.expect_error("latency.csv", "line 4", "column 'e2e_ns'", "integer")

    def test_bad_engaged_flag(self):
        self.rewrite_line("cartesian_command.csv", 10, lambda l: l.rsplit(",", 1)[0] + ",2")
        self.expect_error("cartesian_command.csv", "line 10", "column 'engaged'")

    def test_missing_column(self):
        self.rewrite_line("master_ee.csv", 1, lambda l: l.replace(",joint4_z", ",joint4_w"))
        self.expect_error("master_ee.csv", "line 1", "missing column 'joint4_z'")

    def test_missing_required_file(self):
        os.remove(os.path.join(self.dir, "latency.csv"))
        self.expect_error("latency.csv", "not found")

    def test_malformed_run_json(self):
        path = os.path.join(self.dir, "run.json")
        with open(path, "w") as stream:
            stream.write('{\n  "scenario": {"name": "x"},\n  "scale": {translation: 1}\n}\n')
        self.expect_error("run.json", "line 3", "column")

    def test_bad_rotation_in_run_json(self):
        run = self.read_run_json()
        run["slave_base_R_master_base"] = [[1, 0, 0], [0, 2, 0], [0, 0, 1]]
        self.write_run_json(run)
        self.expect_error("run.json", "slave_base_R_master_base", "rotation")


class CommandLine(Folder):
    def test_bad_arguments_exit_2(self):
        code, _out, err = run_cli(os.path.join(self.tmp, "nowhere"))
        self.assertEqual(code, 2)
        self.assertIn("does not exist", err)
        syn.write(self.dir)
        code, _out, err = run_cli(self.dir, "--format", "jpg")
        self.assertEqual(code, 2)
        code, _out, _err = run_cli()
        self.assertEqual(code, 2)
        code, out, _err = run_cli("--help")
        self.assertEqual(code, 0)
        self.assertIn("--format", out)

    def full_run(self, exe=None):
        syn.write(self.dir)
        code, _out, err = run_cli(self.dir, exe=exe)
        self.assertEqual(code, 0, err)
        self.assertIn("drawing figures", err)  # progress lines on stderr
        report = os.path.join(self.dir, "report")
        with open(os.path.join(report, "summary.json")) as stream:
            summary = json.load(stream)
        expected = ["master_trajectory", "master_path", "master_error", "slave_trajectory",
                    "slave_path", "slave_error", "mapping_error", "constraint", "latency"]
        self.assertEqual(summary["figures"], [f"{name}.png" for name in expected])
        for name in summary["figures"]:
            with open(os.path.join(report, name), "rb") as stream:
                self.assertEqual(stream.read(8), b"\x89PNG\r\n\x1a\n")
        # The file holds what the analysis computes (JSON round trip keeps the numbers).
        direct = analyse(load_recording(self.dir)).summary
        self.assertEqual(summary["slave_tracking"]["max_m"], direct["slave_tracking"]["max_m"])
        self.assertEqual(summary["mapping_path"]["lag_free_rms_m"],
                         direct["mapping_path"]["lag_free_rms_m"])
        with open(os.path.join(report, "summary.md")) as stream:
            text = stream.read()
        self.assertIn("synthetic_line", text)
        self.assertIn(f"{summary['slave_tracking']['max_m'] * 1e3:.3f} mm", text)

    def test_full_run_png(self):
        self.full_run()

    @unittest.skipUnless(os.environ.get("TELEOP_REPORT_EXE"), "TELEOP_REPORT_EXE not set")
    def test_full_run_installed_wrapper(self):
        self.full_run(exe=os.environ["TELEOP_REPORT_EXE"])

    def test_svg_and_out_folder_without_master_desired(self):
        syn.write(self.dir, with_desired=False)
        out = os.path.join(self.tmp, "elsewhere", "rep")
        code, _out, err = run_cli(self.dir, "--out", out, "--format", "svg", "--quiet")
        self.assertEqual(code, 0, err)
        self.assertEqual(err.count("teleop-report: ["), 0)  # --quiet: no progress lines
        with open(os.path.join(out, "summary.json")) as stream:
            summary = json.load(stream)
        self.assertNotIn("master_error.svg", summary["figures"])
        self.assertIn("master_trajectory.svg", summary["figures"])
        for name in summary["figures"]:
            with open(os.path.join(out, name)) as stream:
                self.assertIn("<svg", stream.read(2000))


class Helpers(unittest.TestCase):
    def test_polyline_distance_matches_brute_force(self):
        rng = np.random.default_rng(7)
        polyline = np.cumsum(rng.normal(size=(12, 3)), axis=0)
        polyline[5] = polyline[4]  # a zero-length edge
        points = rng.normal(size=(700, 3)) * 3
        got = point_to_polyline_distance(points, polyline, chunk=64)
        # Brute force: dense samples along each edge; the true distance is below, within the step.
        dense = np.concatenate([a + np.linspace(0, 1, 2001)[:, None] * (b - a)
                                for a, b in zip(polyline[:-1], polyline[1:])])
        brute = np.array([np.min(np.linalg.norm(dense - p, axis=1)) for p in points])
        step = max(np.linalg.norm(b - a) for a, b in zip(polyline[:-1], polyline[1:])) / 2000
        self.assertTrue(np.all(got <= brute + 1e-12))
        self.assertTrue(np.all(brute - got <= step))

    def test_seq_gaps(self):
        stats = seq_stats([3, 4, 7, 6, 6, 10])
        self.assertEqual(stats, {"samples": 6, "lost": 3, "duplicates": 1, "out_of_order": 1})


if __name__ == "__main__":
    unittest.main()
