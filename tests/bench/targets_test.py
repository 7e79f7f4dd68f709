#!/usr/bin/python3
"""bench/targets.py judges the issue-13 targets from a run's numbers: met at and inside a bound,
missed past it, not measured when the run lacks the part."""
import os
import sys
import unittest

sys.path.insert(0, os.path.join(os.path.dirname(os.path.realpath(__file__)), "..", "..", "bench"))
import targets  # noqa: E402


def kinematics(cycle_ns=419.0, step_ns=636.0, kdl_step_ns=5190.0, lm_ns=1950.0, lm_rate=1.0, lma_rate=1.0):
    return [{"name": "titan/ik_cycle_dls", "project_ns": cycle_ns, "kdl_ns": None},
            {"name": "titan/ik_step_dls", "project_ns": step_ns, "kdl_ns": kdl_step_ns,
             "kdl_over_project": kdl_step_ns / step_ns},
            {"name": "titan/ik_position_lm", "project_ns": lm_ns, "kdl_ns": 71000.0, "kdl_over_project": 71000.0 / lm_ns,
             "project_success_rate": lm_rate, "kdl_success_rate": lma_rate}]


def latency(p50=1.3, p99=1.5, cpu=(1.5, 1.2, 1.0), lost=0, netns=True, eight_p50=900.0):
    rate = {"rate_hz": 1000.0, "lost": lost, "master_samples_in_window": 61000, "overhead_ratio": 4.0,
            "overhead_ratio_p99": 3.0,
            "open": {"ratio_p50": p50, "ratio_p99": p99, "ratio_system_shape_p50": 1.1, "ratio_system_shape_p99": 1.2,
                     "lost": lost, "master_samples_in_window": 61000,
                     "cpu_ratio_chain": dict(zip(targets.STATIONS, cpu)), "cpu_ratio_system_shape": {}}}
    growth = [{"rate_hz": 1000.0, "slaves": 1, "slaves_reporting": 1, "e2e_p50_us_median": 600.0},
              {"rate_hz": 1000.0, "slaves": 8, "slaves_reporting": 8, "e2e_p50_us_median": eight_p50}]
    doc = {"rates": [rate], "growth": growth, "netns": [], "growth_deployment": "local_open.yaml"}
    if netns:
        doc["netns"] = [{"rate_hz": 1000.0, "overhead_ratio": p50, "overhead_ratio_p99": p99}]
    else:
        doc["netns_skipped"] = "not root"
    return doc


def verdicts(rows, word):
    return [r["verdict"] for r in rows if word in r["target"]]


class Targets(unittest.TestCase):
    def test_at_the_bounds_every_target_is_met(self):
        rows = targets.targets(kinematics(step_ns=600.0, kdl_step_ns=4800.0), latency())
        self.assertEqual({r["verdict"] for r in rows}, {"met", "stated"}, rows)

    def test_past_each_bound_it_is_missed(self):
        cases = {"e2e p50": latency(p50=1.31), "netns": latency(p99=1.51), "CPU": latency(cpu=(1.0, 1.51, 1.0)),
                 "0 lost": latency(lost=1), "8 slaves": latency(eight_p50=901.0)}
        for word, doc in cases.items():
            with self.subTest(word):
                self.assertIn("missed", verdicts(targets.targets(kinematics(), doc), word))
        rows = targets.targets(kinematics(step_ns=601.0), latency())
        self.assertEqual(verdicts(rows, "titan/ik_step_dls"), ["missed"])
        rows = targets.targets(kinematics(lm_rate=0.99), latency())
        self.assertEqual(verdicts(rows, "position solve"), ["missed"])

    def test_a_part_not_run_is_not_measured(self):
        rows = targets.targets(kinematics(), latency(netns=False))
        self.assertEqual(verdicts(rows, "netns"), ["not measured"])
        self.assertIn("not root", [r["measured"] for r in rows if "netns" in r["target"]][0])
        rows = targets.targets(kinematics(), None)
        self.assertIn("not measured", [r["verdict"] for r in rows])

    def test_markdown_has_a_row_per_target(self):
        rows = targets.targets(kinematics(), latency())
        table = [line for line in targets.markdown(rows) if line.startswith("| ") and "verdict" not in line]
        self.assertEqual(len(table), len(rows))


if __name__ == "__main__":
    unittest.main()
