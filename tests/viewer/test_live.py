"""teleop-view attached to a running loopback system (teleop-launch on a private DDS domain):
the page's EE positions are the recorded ones, sample for sample; with a second viewer attached
(two WebSocket clients, one dropped mid-run), the run completes, it lost no samples, and the
stations ran as without a viewer (judged from the run's own record, not from timings).

On the open deployment (local_open.yaml, launch_harness.open_deployment()): a viewer is a DDS
participant of its own, started before the run, and Fast DDS 2.9.1 sometimes never finishes the
DDS Security handshake of one pair of participants (docs/security.md "Known problems");
teleop-launch starts its own stations again when that happens, but a viewer that never hears the
master would fail this test for a reason that is not the viewer's. Under security the viewer
joins with the viewer identity, which security_access reads the streams with.
"""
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
from recording_report.csv_table import FLOAT, INT, STR, read_table  # noqa: E402

# The demo (about 8 s of motion): long enough for a page drawn in software next to the system.
SCENARIO = os.path.join(os.path.dirname(os.path.dirname(HERE)), "config", "scenarios", "demo.yaml")


def start_viewer(deployment, domain_id, log_path):
    return start_viewer_args(deployment, domain_id, log_path, ["--scenario", SCENARIO, "--rate-hz", "10"])


def start_viewer_args(deployment, domain_id, log_path, args):
    """teleop-view on --port 0 with args; returns (process, page URL) once it serves."""
    exe = os.path.join(lh.env_path("TELEOP_BIN_DIR"), "teleop-view")
    log = open(log_path, "w")
    proc = subprocess.Popen([exe, "--config", deployment, "--domain-id", str(domain_id), "--port", "0", *args],
                            stdout=subprocess.PIPE, stderr=log, text=True)
    deadline = time.monotonic() + 30
    line = ""
    while time.monotonic() < deadline:
        line = proc.stdout.readline()
        if "page at " in line:
            return proc, line.split("page at ")[1].strip()
        if proc.poll() is not None:
            break
    proc.kill()
    raise AssertionError(f"teleop-view did not start: {line}")


class LiveViewer(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        if not os.path.exists(os.environ.get("TELEOP_CHROMIUM", "/usr/bin/chromium")):
            raise unittest.SkipTest("no /usr/bin/chromium (Debian package chromium)")
        source = lh.env_path("TELEOP_SOURCE_DIR", lh.SOURCE_DIR)
        deployment = lh.open_deployment()
        domain_id = lh.test_domain_id()
        work = lh.env_path("TELEOP_ITEST_WORK_DIR")
        os.makedirs(work, exist_ok=True)
        # An earlier run's "opened" must not start this run.
        cls.pages_path = lh.fresh_path(work, "viewer_live_pages.jsonl")
        cls.viewers = [start_viewer(deployment, domain_id, os.path.join(work, f"viewer_{n}.log")) for n in "ab"]
        node = os.environ.get("TELEOP_NODE", "node")
        # The browser is the test's own instrument: niced and fed 10 frames/s, so its software
        # WebGL does not take the cores from the stations it watches on 2 cores.
        cls.pages = subprocess.Popen([node, os.path.join(HERE, "live_pages.mjs"), cls.viewers[0][1], cls.viewers[1][1],
                                      cls.pages_path], preexec_fn=lambda: os.nice(15))
        deadline = time.monotonic() + 150
        while time.monotonic() < deadline and cls.pages.poll() is None:
            if os.path.exists(cls.pages_path) and '"opened"' in open(cls.pages_path).read():
                break
            time.sleep(0.1)
        try:
            cls.launch = lh.LaunchRun("viewer_live", SCENARIO, domain_id, deployment=deployment).run()
        finally:
            time.sleep(0.5)  # the last frames of the run reach the pages
            cls.pages_code = lh.stop_child(cls.pages, 30, signal.SIGTERM)
            cls.viewer_codes = [lh.stop_child(proc, 15) for proc, _ in cls.viewers]
        with open(cls.pages_path) as f:
            cls.lines = [json.loads(line) for line in f if line.strip()]
        cls.samples = [line["a1"] for line in cls.lines if "a1" in line and "error" not in line["a1"]]

    def test_run_completed(self):
        self.assertEqual(self.launch.returncode, 0, self.launch.describe())
        self.assertEqual(self.launch.run_json()["result"], "ok")

    def test_viewers_and_pages_ended_cleanly(self):
        self.assertEqual(self.pages_code, 0)
        self.assertEqual(self.viewer_codes, [0, 0])
        closed = [line for line in self.lines if line.get("closed") == "b2"]
        self.assertTrue(closed, "the second viewer's client b2 was not closed mid-run")
        end = [line for line in self.lines if line.get("end")]
        self.assertTrue(end and end[0]["errors"] == [], f"console errors: {end}")
        self.assertIsNone(end[0]["b1"]["error"], f"client b1: {end[0]['b1']}")
        self.assertGreater(end[0]["b1"]["framesReceived"], closed[0]["b1_frames"],
                           "the second viewer stopped sending to b1 after b2 went away")

    def test_no_samples_lost(self):
        counts = self.launch.report()["counts"]
        for key in ("master_lost", "slave_lost", "commands_lost"):
            self.assertEqual(counts[key], 0, f"{key}: {counts}")

    def test_stations_unaffected(self):
        """The stations' own reports: engaged, never faulted, e-stopped or timed out."""
        status = self.launch.status()
        states = {}
        for station, state in zip(status["station"], status["state"]):
            states.setdefault(station, set()).add(state)
        self.assertIn("engaged", states.get("slave", set()), states)
        for station, seen in states.items():
            self.assertFalse(seen & {"fault", "estopped"}, f"{station}: {seen}")
        # While the master streamed (after its end the slave times out and holds, by design).
        master = read_table(self.launch.path("master_joint_state.csv"), {"t_ns": INT}, None, 0, False, True, False)
        last_master_ns = int(max(master["t_ns"]))
        table = read_table(self.launch.path("status.csv"), {"t_ns": INT, "station": STR, "hold_reason": STR},
                           None, 0, True, True, False)
        reasons = {r for t, s, r in zip(table["t_ns"], table["station"], table["hold_reason"])
                   if s == "slave" and r and t <= last_master_ns}
        self.assertNotIn("command_timeout", reasons, f"the slave timed out while the master streamed: {reasons}")

    def test_page_ee_is_the_recorded_ee(self):
        """Every master and slave EE the page showed is the recorder's FK of that very sample."""
        master = read_table(self.launch.path("master_ee.csv"), {"t_ns": INT, "seq": INT, "x": FLOAT, "y": FLOAT,
                                                             "z": FLOAT}, None, 0, False, True, False)
        slave = read_table(self.launch.path("slave_ee.csv"), {"t_ns": INT, "seq": INT, "x": FLOAT, "y": FLOAT,
                                                           "z": FLOAT}, None, 0, False, True, False)
        recorded = {}
        # teleop-launch may have started the run twice (--start-attempts: a start whose stations
        # were not ready): the page saw the first start's samples too, which the recording (of
        # the second start) does not hold. Only samples from the recording's start on count.
        # Likewise the slave's last samples after the recorder stopped (the slave stops last).
        first_ns = {arm: int(min(table["t_ns"])) for arm, table in (("master", master), ("slave", slave))}
        last_ns = {arm: int(max(table["t_ns"])) for arm, table in (("master", master), ("slave", slave))}
        for arm, table in (("master", master), ("slave", slave)):
            # By sequence number (one writer per arm in this run): the page's t_ns went through a
            # JavaScript number, which does not hold a nanosecond wall-clock time exactly.
            recorded[arm] = {int(s): (x, y, z) for s, x, y, z in
                             zip(table["seq"], table["x"], table["y"], table["z"])}
        seen = {"master": set(), "slave": set()}
        for sample in self.samples:
            for arm in ("master", "slave"):
                a = sample.get(arm)
                # t_ns went through a JavaScript number (about 0.2 us resolution): 1 ms margin.
                if not a or not first_ns[arm] - 1e6 <= a["t_ns"] <= last_ns[arm] + 1e6:
                    continue
                key = a["seq"]
                self.assertIn(key, recorded[arm], f"{arm} sample {key} on the page is not in the recording "
                                                  f"(seq {min(recorded[arm])}..{max(recorded[arm])})")
                for page_value, recorded_value in zip(a["ee"], recorded[arm][key]):
                    self.assertAlmostEqual(page_value, recorded_value, delta=1e-6)
                seen[arm].add(key)
        # The page followed the run: many distinct samples, in order.
        for arm in ("master", "slave"):
            self.assertGreater(len(seen[arm]), 10, f"{arm}: only {len(seen[arm])} distinct samples on the page")
        order = [s["master"]["seq"] for s in self.samples if s.get("master") and s["master"]["t_ns"] >= first_ns["master"] - 1e6]
        self.assertEqual(order, sorted(order), "the page's master samples went back")

    def test_lag_in_display_frames(self):
        """How many master samples the recorder had received after the one the page showed,
        by the time of the frame: reported, not asserted (a timing on a loaded 2-core machine)."""
        master = read_table(self.launch.path("master_joint_state.csv"), {"seq": INT, "arrival_mono_ns": INT},
                            None, 0, False, True, False)
        arrivals = sorted(zip(master["arrival_mono_ns"], master["seq"]))
        lags = []
        for s in self.samples:
            if not s.get("master"):
                continue
            newest = [seq for t, seq in arrivals if t <= s["frame_mono_ns"]]
            if newest:
                lags.append(max(newest) - s["master"]["seq"])
        lags.sort()
        if lags:
            print(f"page behind the recorder by (master samples at 100 Hz; a 10 Hz frame is ~10): "
                  f"median {lags[len(lags) // 2]}, 95 % {lags[int(0.95 * (len(lags) - 1))]}, max {lags[-1]}",
                  file=sys.stderr)


if __name__ == "__main__":
    lh.unittest_main()
