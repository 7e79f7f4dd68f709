"""teleop-view says when a station it expects is silent, and rejoins: a viewer started on the
secured local deployment before any station shows "no data from <station> ... (not heard since
the viewer started)" on its page and in its log, re-creates its participant after
--rejoin-after-s, then (its new participant) draws the run as it happens, the banner gone, and
once the stations have stopped says "no data from ..." again and logs which streams went silent.
Issue: a viewer whose participant never heard a station showed the first Status for a whole run
without a word (docs/viewer.md, "Silence and rejoin")."""
import json
import os
import signal
import subprocess
import sys
import time
import unittest

HERE = os.path.dirname(os.path.realpath(__file__))
sys.path.insert(0, os.path.join(os.path.dirname(HERE), "integration"))

import launch_harness as lh  # noqa: E402
from test_live import start_viewer_args  # noqa: E402

SOURCE = lh.env_path("TELEOP_SOURCE_DIR", lh.SOURCE_DIR)
SCENARIO = os.path.join(SOURCE, "config", "scenarios", "titan_dls_plus_z.yaml")
DEPLOYMENT = os.path.join(SOURCE, "config", "deployments", "local.yaml")  # secured
STATIONS = ("master", "mapper", "slave")


def wait_until(predicate, timeout_s, what):
    deadline = time.monotonic() + timeout_s
    while time.monotonic() < deadline:
        if predicate():
            return
        time.sleep(0.1)
    raise AssertionError(f"timed out after {timeout_s} s waiting for {what}")


def all_silent(line):
    """A page state naming every station, each with all its streams silent."""
    silent = line.get("silent") or []
    return len(silent) == 3 and all(s["all"] for s in silent)


def read_lines(path):
    if not os.path.exists(path):
        return []
    with open(path) as f:
        return [json.loads(line) for line in f if line.strip().endswith("}")]


class SilenceAndRejoin(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        if not os.path.exists(os.environ.get("TELEOP_CHROMIUM", "/usr/bin/chromium")):
            raise unittest.SkipTest("no /usr/bin/chromium (Debian package chromium)")
        domain_id = lh.test_domain_id()
        work = lh.env_path("TELEOP_ITEST_WORK_DIR")
        os.makedirs(work, exist_ok=True)
        cls.pages_path = lh.fresh_path(work, "viewer_silence_pages.jsonl")
        cls.log_path = lh.fresh_path(work, "viewer_silence.log")
        cls.viewer, url = start_viewer_args(
            DEPLOYMENT, domain_id, cls.log_path,
            ["--scenario", SCENARIO, "--rate-hz", "10", "--silence-s", "1.5", "--rejoin-after-s", "3"])
        node = os.environ.get("TELEOP_NODE", "node")
        cls.pages = subprocess.Popen([node, os.path.join(HERE, "silence_page.mjs"), url, cls.pages_path],
                                     preexec_fn=lambda: os.nice(15))
        try:
            # Before any station: the page names all three, and the viewer rejoins once.
            wait_until(lambda: any(len(line.get("silence") or []) == 3 for line in read_lines(cls.pages_path)),
                       150, "the page to name three silent stations")
            wait_until(lambda: any(len(line.get("silence") or []) == 3 and line.get("rejoins", 0) >= 1
                                   for line in read_lines(cls.pages_path)), 30, "the page to show the rejoin")
            cls.before_run_lines = len(read_lines(cls.pages_path))
            cls.launch = lh.LaunchRun("viewer_silence", SCENARIO, domain_id, deployment=DEPLOYMENT).run()
            cls.after_run_lines = len(read_lines(cls.pages_path))
            # After the run: the stations are gone; the page says so again.
            wait_until(lambda: any(all_silent(line) for line in read_lines(cls.pages_path)[cls.after_run_lines:]),
                       30, "the page to name the stopped stations, every stream of each")
        finally:
            cls.pages_code = lh.stop_child(cls.pages, 30, signal.SIGTERM)
            cls.viewer_code = lh.stop_child(cls.viewer, 15)
        cls.lines = read_lines(cls.pages_path)
        cls.states = [line for line in cls.lines if "silence" in line]
        with open(cls.log_path) as f:
            cls.log = f.read()

    def test_run_completed(self):
        self.assertEqual(self.launch.returncode, 0, self.launch.describe())

    def test_before_the_run_the_page_names_every_station_never_heard(self):
        before = [s for s in self.lines[:self.before_run_lines] if "silence" in s]
        full = [s for s in before if all_silent(s)]
        self.assertTrue(full, before[-3:])
        texts = full[-1]["silence"]
        for station, text in zip(STATIONS, texts):
            self.assertIn(f"no data from {station} for ", text)
            self.assertIn("not heard since the viewer started", text)
        self.assertGreaterEqual(full[-1]["rejoins"], 1, "the banner counts the rejoin")
        for station in STATIONS:
            self.assertIn(f"teleop-view: no status from {station} for ", self.log)

    def test_during_the_run_the_page_moves_and_the_banner_is_gone(self):
        during = self.states[self.before_run_lines:self.after_run_lines]
        clear = [s for s in during if not s["silence"] and s["stations"].get("slave") == "engaged"]
        self.assertTrue(clear, f"the banner never cleared while the slave was engaged: {during[-3:]}")
        seqs = [s["master_seq"] for s in during if s["master_seq"] is not None and not s["silence"]]
        self.assertGreater(len(set(seqs)), 10, "the page did not follow the master after the rejoin")
        # A run that teleop-launch started again (a stalled DDS Security handshake, run.json's
        # start_attempts) has a new master whose counter starts again: one step back per restart,
        # and in order within each start.
        backs = sum(1 for a, b in zip(seqs, seqs[1:]) if b < a)
        self.assertLessEqual(backs, self.launch.start_attempts() - 1,
                             f"the page's master samples went back ({self.launch.start_attempts()} start(s)): {seqs}")
        self.assertIn("teleop-view: slave status heard, ", self.log)  # first heard, after the rejoin

    def test_after_the_run_the_page_says_the_stations_went_silent(self):
        after = [s for s in self.states[self.after_run_lines:] if all_silent(s)]
        self.assertTrue(after)
        for station, text in zip(STATIONS, after[-1]["silence"]):
            self.assertIn(f"no data from {station} for ", text)
            self.assertNotIn("not heard since", text)

    def test_viewer_and_page_ended_cleanly(self):
        self.assertEqual(self.pages_code, 0)
        end = [line for line in self.lines if line.get("end")]
        self.assertTrue(end and end[0]["errors"] == [], f"page errors: {end}")
        self.assertEqual(self.viewer_code, 0, self.log[-2000:])  # every station was heard
        self.assertRegex(self.log, r"rejoining the DDS domain with a new participant \(rejoin 1\): no data from master")


if __name__ == "__main__":
    lh.unittest_main()
