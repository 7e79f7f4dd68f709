#!/usr/bin/python3
"""A stalled run is told from a quiet one (tools/report/recording_report/master_clock.py, issue 25):
the chapter 6 figures are drawn only from runs whose master scenario kept up with the wall clock.
Synthetic master_joint_state.csv files: a quiet run (10 ms steps with 1 ms jitter), a run whose
master was descheduled for 0.3 s once (what drew a wrong jla_minus_x figure), and one that falls
behind slowly (6 % over the run); scenario_results.py --check-quiet exits 3 on the stalled ones
and names the drift."""
import json
import os
import random
import subprocess
import sys
import tempfile
import unittest

HERE = os.path.dirname(os.path.realpath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))
sys.path.insert(0, os.path.join(ROOT, "tools", "report"))

from recording_report.master_clock import master_clock  # noqa: E402

STEP_NS = 10_000_000
ENGAGE_NS = 1_700_000_000_000_000_000


def write_run(folder, times_ns):
    """A run folder whose master samples (seq 1, 2, ...) were published at times_ns."""
    os.makedirs(folder, exist_ok=True)
    t = ENGAGE_NS
    with open(os.path.join(folder, "master_joint_state.csv"), "w") as f:
        f.write("t_ns,seq,q1\n")
        for seq, t in enumerate(times_ns, start=1):
            f.write(f"{t},{seq},0\n")
    with open(os.path.join(folder, "run.json"), "w") as f:
        json.dump({"time_step_s": STEP_NS * 1e-9, "engage_ns": ENGAGE_NS, "end_ns": t + 1}, f)
    return folder


def quiet_times(n, rng):
    """A rate loop on an absolute schedule: each sample up to 1 ms late, the lateness not summed."""
    return [ENGAGE_NS + k * STEP_NS + rng.randint(0, 1_000_000) for k in range(1, n + 1)]


class MasterClockCheck(unittest.TestCase):
    def setUp(self):
        self.tmp = tempfile.mkdtemp(prefix="teleop_master_clock_")
        self.rng = random.Random(3)

    def clock(self, folder):
        with open(os.path.join(folder, "run.json")) as f:
            run = json.load(f)
        return master_clock(os.path.join(folder, "master_joint_state.csv"), run["time_step_s"], run["engage_ns"],
                            run["end_ns"])

    def check_quiet(self, folder):
        return subprocess.run(["/usr/bin/python3", os.path.join(ROOT, "tools", "scenario_results.py"),
                               "--check-quiet", folder], capture_output=True, text=True, timeout=60)

    def test_a_quiet_run_is_quiet(self):
        run = write_run(os.path.join(self.tmp, "quiet"), quiet_times(900, self.rng))
        clock = self.clock(run)
        self.assertFalse(clock.stalled(), clock.describe())
        self.assertLess(abs(clock.drift_s), 0.002)
        self.assertEqual(self.check_quiet(run).returncode, 0)

    def test_one_descheduled_master_is_a_stalled_run(self):
        times = quiet_times(900, self.rng)
        # 0.3 s without a master sample from sample 320 on; the schedule does not catch up.
        times = times[:320] + [t + 300_000_000 for t in times[320:]]
        run = write_run(os.path.join(self.tmp, "stall"), times)
        clock = self.clock(run)
        self.assertTrue(clock.stalled(), clock.describe())
        self.assertAlmostEqual(clock.drift_s, 0.3, delta=0.002)
        done = self.check_quiet(run)
        self.assertEqual(done.returncode, 3, done.stdout + done.stderr)
        self.assertIn("stalled", done.stderr)
        self.assertIn("behind the wall clock", done.stderr)

    def test_a_master_falling_behind_slowly_is_a_stalled_run(self):
        run = write_run(os.path.join(self.tmp, "slow"), [ENGAGE_NS + int(k * STEP_NS * 1.06) for k in range(1, 901)])
        clock = self.clock(run)
        self.assertLess(clock.max_gap_s, 2 * STEP_NS * 1e-9)  # no single gap gives it away
        self.assertTrue(clock.stalled(), clock.describe())
        self.assertEqual(self.check_quiet(run).returncode, 3)


if __name__ == "__main__":
    unittest.main()
