#!/usr/bin/python3
"""A slave arm behind a driver plugin that fails (docs/drivers.md; issue 23, "Bad plugins"), with
the real processes: teleop-launch runs the demo with the slave on the test plugin faulty_arm
(tests/support/driver_plugins/faulty_arm_plugin.cpp), which logs every set-point it receives.

    TELEOP_BIN_DIR=build/bin TELEOP_TEST_DRIVER_DIR=build/test_drivers TELEOP_ITEST_DOMAIN=158 \\
        /usr/bin/python3 tests/integration/test_driver_faults.py -v

ArmFaultMidRun: the arm reports a fault 3 s after the driver's activation (some 1-2 s into the
engaged run). Properties:
- the slave reports STATION_FAULT with hold_reason driver_fault and the plugin's own text;
- no set-point reaches the plugin from the moment the recorder heard the fault until the RESET
  (the station stops writing; the fault's own cycle is the last write);
- an ENGAGE before the RESET leaves it faulted;
- at the RESET the plugin activates again (recover: 1) and finds the arm moved by 0.05 rad in q1
  while it was off; the first set-point after the RESET is that measured pose (never driven back),
  the slave is idle, and the next ENGAGE engages it again and set-points flow.
StartUpFailures: a plugin whose configure fails, a missing plugin file, a plugin of another ABI:
teleop-slave exits 1 with one message naming the plugin and the problem, and writes nothing.
"""
import os
import subprocess
import sys
import tempfile
import unittest

sys.path.insert(0, os.path.dirname(os.path.realpath(__file__)))

import launch_harness as lh  # noqa: E402

RESET_S = 5.0
ENGAGE_WHILE_FAULTED_S = 4.5
ENGAGE_AGAIN_S = 5.5
FAULT_AFTER_S = 3.0
MOVED_RAD = 0.05


def test_drivers():
    return lh.env_path("TELEOP_TEST_DRIVER_DIR")


def write_deployment(folder, params):
    """The open loopback deployment with the slave on faulty_arm and `params`."""
    source = lh.env_path("TELEOP_SOURCE_DIR", lh.SOURCE_DIR)
    path = os.path.join(folder, "faulty_arm.yaml")
    lines = [f"base: {os.path.join(source, 'config', 'deployments', 'local_open.yaml')}",
             "slave_station:", "  driver: plugin",
             f"  driver_plugin: {os.path.join(test_drivers(), 'libteleop_test_faulty_arm.so')}",
             "  driver_params:"] + [f"    {k}: {v}" for k, v in params.items()]
    with open(path, "w") as f:
        f.write("\n".join(lines) + "\n")
    return path


class ArmFaultMidRun(lh.RunAssertions, unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.folder = lh.side_folder("driver_fault_plugin")
        cls.write_log = lh.fresh_path(cls.folder, "writes.log")
        deployment = write_deployment(cls.folder, {"fault_after_s": FAULT_AFTER_S, "recover": 1,
                                                   "move_on_activate_rad": MOVED_RAD, "write_log": cls.write_log})
        cls.run_ = lh.LaunchRun("driver_fault", "config/scenarios/demo.yaml", lh.test_domain_id(),
                                deployment=deployment,
                                events=(f"{ENGAGE_WHILE_FAULTED_S}=engage", f"{RESET_S}=reset",
                                        f"{ENGAGE_AGAIN_S}=engage")).run()
        # (mono_ns, [q1..qN]) of each set-point the plugin received.
        cls.writes = lh.read_timed_rows(cls.write_log)

    def slave_status(self):
        return self.run_.station_status("slave")

    def first_fault(self):
        faults = [row for row in self.slave_status() if row[1] == "fault"]
        self.assertTrue(faults, f"the slave never reported a fault\n{self.run_.describe()}")
        return faults[0]

    def test_run_completed_and_plugin_was_loaded(self):
        self.assertEqual(self.run_.returncode, 0, self.run_.describe())
        self.assertIn("driver plugin faulty_arm (", self.run_.log("slave"))
        self.assertGreater(len(self.writes), 50, "the plugin received hardly any set-points: vacuous")

    def test_fault_is_reported_with_the_plugins_text(self):
        _, state, reason, message = self.first_fault()
        self.assertEqual(reason, "driver_fault")
        self.assertIn("hydraulic pressure lost (fault 7)", message)
        self.assertLess(self.first_fault()[0], self.event_mono_ns(f"{ENGAGE_WHILE_FAULTED_S}=engage"),
                        "the fault came after the scripted engage: the run's timing does not test what it says")

    def test_nothing_is_written_while_faulted(self):
        fault_mono = self.first_fault()[0]
        reset_mono = self.event_mono_ns(f"{RESET_S}=reset")
        during = [t for t, _ in self.writes if fault_mono <= t < reset_mono]
        self.assertEqual(during, [], f"{len(during)} set-points reached the faulted arm")
        before = [t for t, _ in self.writes if t < fault_mono]
        self.assertTrue(before, "no write before the fault: vacuous")

    def test_engage_does_not_clear_the_fault(self):
        engage_mono = self.event_mono_ns(f"{ENGAGE_WHILE_FAULTED_S}=engage")
        reset_mono = self.event_mono_ns(f"{RESET_S}=reset")
        between = [state for t, state, _, _ in self.slave_status() if engage_mono + int(0.1e9) <= t < reset_mono]
        self.assertTrue(between, "no slave status between the engage and the reset: vacuous")
        self.assertEqual(set(between), {"fault"}, "the fault cleared without a RESET")

    def test_reset_starts_from_the_moved_arm_and_engages_again(self):
        reset_mono = self.event_mono_ns(f"{RESET_S}=reset")
        before = [q for t, q in self.writes if t < reset_mono]
        after = [q for t, q in self.writes if t >= reset_mono]
        self.assertTrue(after, "no set-point after the RESET: the driver was not activated again")
        # The first set-point after the RESET is the arm where it was found (q1 moved 0.05 rad
        # while the driver was off), not where it was last commanded.
        self.assertAlmostEqual(after[0][0], before[-1][0] + MOVED_RAD, delta=1e-6)
        for j in range(1, len(after[0])):
            self.assertAlmostEqual(after[0][j], before[-1][j], delta=1e-6)
        self.assert_reset_to_idle_then_engaged(self.slave_status(), reset_mono,
                                               self.event_mono_ns(f"{ENGAGE_AGAIN_S}=engage"))
        self.assertIn("RESET: the driver is active again", self.run_.log("slave"))


class StartUpFailures(unittest.TestCase):
    """teleop-slave alone, one bad driver each: exit 1 and one clear message, nothing written."""

    def start_slave(self, deployment):
        bin_dir = lh.env_path("TELEOP_BIN_DIR")
        return subprocess.run([os.path.join(bin_dir, "teleop-slave"), "--config", deployment, "--domain-id",
                               str(lh.test_domain_id())], capture_output=True, text=True, timeout=30)

    def test_configure_failure_stops_start_up(self):
        with tempfile.TemporaryDirectory() as folder:
            log = os.path.join(folder, "writes.log")
            r = self.start_slave(write_deployment(folder, {"fail_configure": 1, "write_log": log}))
            self.assertEqual(r.returncode, 1, r.stdout + r.stderr)
            self.assertIn("configure failed: the arm's controller does not answer", r.stderr)
            self.assertIn("libteleop_test_faulty_arm.so", r.stderr)
            self.assertFalse(os.path.exists(log), "a set-point reached the arm")

    def test_missing_and_foreign_plugins_stop_start_up(self):
        with tempfile.TemporaryDirectory() as folder:
            deployment = write_deployment(folder, {})
            for plugin, expected in (("/nonexistent/libarm.so", "/nonexistent/libarm.so: no such file"),
                                     (os.path.join(test_drivers(), "libteleop_test_wrong_abi.so"),
                                      "built for driver ABI version 3, this station speaks 2"),
                                     ("titan_can", "no libtitan_can.so in")):
                with open(deployment) as f:
                    text = f.read()
                bad = os.path.join(folder, "bad.yaml")
                with open(bad, "w") as f:
                    f.write(text.replace(os.path.join(test_drivers(), "libteleop_test_faulty_arm.so"), plugin))
                r = self.start_slave(bad)
                self.assertEqual(r.returncode, 1, r.stdout + r.stderr)
                self.assertIn(expected, r.stderr)


if __name__ == "__main__":
    lh.unittest_main()
