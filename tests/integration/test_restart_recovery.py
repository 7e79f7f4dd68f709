#!/usr/bin/python3
"""Restarts are heard again (issue 20, item 9; docs/restart_recovery.md): each station in turn is
killed with SIGKILL and started again CYCLES times (5) in one teleop-launch run, judged by
bench/restart/restart_cycles.py from the recording:

- every restart is heard (its first sample reaches the launcher's recorder, a participant that
  stayed up) and hears (it receives its input: the mapper the master's samples, the slave the
  mapper's commands, the master the operator's ENGAGE) within TARGET_S (2 s), and teleoperation
  through all three stations is back before the next kill;
- the stations that stay up are not disturbed: no gap longer than OTHERS_GAP_S in their streams;
- with the shared-memory profile (teleop_participant), a restarted mapper listens on ports that are
  new to every writer: not the killed process's numbers, and no live process still maps a removed
  segment of them (the cause of the 2-4 s and unbounded restarts of Fast DDS 2.9's own participant
  ids; bench/restart/profiles_fastdds_ids.xml makes that test fail).

On the open deployment (local_open.yaml: the transport alone) every restart must meet the target.
On the secured one (local.yaml) DDS Security's matching in Fast DDS 2.9.1 delays some of the
restarts' pairs beyond 2 s, or beyond the cycle (8 % of the cycles of bench/results/restart.md, a
loaded machine): there at most SECURED_BAD_ALLOWED of the 5 cycles may go wrong, which fails when
restarts go wrong as a rule.

The 50-cycle version is the benchmark (bench/restart/run.sh; results in bench/results/restart.md).
One class per run, all on one DDS domain (TELEOP_ITEST_DOMAIN; the runs are serial):

    TELEOP_BIN_DIR=build/bin TELEOP_ITEST_DOMAIN=200 TELEOP_PKI_DIR=build/pki/local \\
        /usr/bin/python3 tests/integration/test_restart_recovery.py -v
"""
import json
import os
import subprocess
import sys
import unittest

sys.path.insert(0, os.path.dirname(os.path.realpath(__file__)))

import launch_harness as lh  # noqa: E402

CYCLES = 5
# The restart target of item 9.
TARGET_S = 2.0
# A station that stays up may miss this much of a stream during another's restart: above the
# slave's 0.25 s command timeout plus scheduling on a loaded 2-core machine, far below the 2-4 s
# gaps that Fast DDS 2.9's shared memory caused (bench/results/restart.md).
OTHERS_GAP_S = 0.5
# Secured restarts that may go wrong (of CYCLES): late beyond TARGET_S, or the loop not back before
# the next kill (the restarted mapper's commands not matched at the slave). The 50-cycle benchmark
# on a loaded machine saw 8 % of the secured cycles go wrong (bench/results/restart.md): three or
# more of five then happen in 0.4 % of the runs, while restarts broken as a rule (Fast DDS's own
# shared-memory ids: 0 of 150 within 2 s) fail at once. The open deployment allows none.
SECURED_BAD_ALLOWED = 2


def run_cycles(station, name, participant_profile=None, deployment="local.yaml"):
    """restart_cycles.py's run of `station` (CYCLES cycles) into the work folder; its cycles.json."""
    source = lh.env_path("TELEOP_SOURCE_DIR", lh.SOURCE_DIR)
    out = os.path.join(lh.work_dir(), name)
    cmd = ["/usr/bin/python3", os.path.join(source, "bench", "restart", "restart_cycles.py"), "run",
           "--station", station, "--cycles", str(CYCLES), "--domain-id", str(lh.test_domain_id()),
           "--bin-dir", lh.env_path("TELEOP_BIN_DIR"), "--out", out,
           "--deployment", os.path.join(source, "config", "deployments", deployment), "--label", name]
    if participant_profile:
        cmd += ["--participant-profile", participant_profile]
    done = subprocess.run(cmd, capture_output=True, text=True, timeout=300)
    path = os.path.join(out, "cycles.json")
    if not os.path.exists(path):
        raise AssertionError(f"{' '.join(cmd)} wrote no {path} (exit {done.returncode}):\n{done.stdout}\n{done.stderr}")
    with open(path) as f:
        return json.load(f), f"{' '.join(cmd)}\nexit {done.returncode}\n{done.stdout}{done.stderr}"


class RestartChecks:
    """The checks of one run (a mixin: each station's class below is the unittest.TestCase)."""

    STATION = None
    PROFILE = None  # the deployment's own (UDPv4 only)
    DEPLOYMENT = "local_open.yaml"
    BAD_ALLOWED = 0
    OTHERS_BAD_ALLOWED = 0  # cycles in which a station that stayed up may lose its stream

    @classmethod
    def setUpClass(cls):
        name = (f"restart_recovery_{cls.STATION}_{os.path.splitext(cls.DEPLOYMENT)[0]}"
                + (f"_{cls.PROFILE}" if cls.PROFILE else ""))
        cls.result, cls.info = run_cycles(cls.STATION, name, cls.PROFILE, cls.DEPLOYMENT)
        cls.cycles = cls.result["cycles"]

    def describe(self):
        rows = [f"cycle {c['cycle']}: heard {c['heard_s']} s, hears {c['hears_s']} s, loop {c['loop_s']} s, "
                f"ports {c['old_ports']} -> {c['new_ports']}, stale writers {c['stale_writers']}, "
                f"others' longest gap {c['others_max_gap_s']}" for c in self.cycles]
        return self.info + "\n" + "\n".join(rows)

    def test_run_finished(self):
        self.assertEqual(self.result["result"], "ok", self.describe())
        self.assertEqual(len(self.cycles), CYCLES, self.describe())

    def late(self):
        return [c["cycle"] for c in self.cycles if c["recovered_s"] is None or c["recovered_s"] > TARGET_S]

    def loop_missing(self):
        return [c["cycle"] for c in self.cycles if c["loop_s"] is None]

    def test_every_restart_heard_and_hearing_within_target(self):
        late = self.late()
        bad = sorted(set(late) | set(self.loop_missing()))
        self.assertLessEqual(len(bad), self.BAD_ALLOWED,
                             f"cycles late beyond {TARGET_S} s {late} or without the loop back {self.loop_missing()}, "
                             f"{self.BAD_ALLOWED} allowed\n" + self.describe())

    def test_teleoperation_back_before_the_next_kill(self):
        # A late cycle may also miss the loop; it is counted once, above.
        missing = [c for c in self.loop_missing() if c not in self.late()]
        self.assertLessEqual(len(missing), self.BAD_ALLOWED,
                             f"cycles in which no command from a master sample after the restart reached the slave: "
                             f"{missing}, {self.BAD_ALLOWED} allowed\n" + self.describe())

    def test_others_not_disturbed(self):
        disturbed = [(c["cycle"], c["others_max_gap_s"]) for c in self.cycles
                     if max(c["others_max_gap_s"].values()) > OTHERS_GAP_S]
        self.assertLessEqual(len(disturbed), self.OTHERS_BAD_ALLOWED,
                             f"a station that stayed up lost its stream for more than {OTHERS_GAP_S} s: {disturbed}, "
                             f"{self.OTHERS_BAD_ALLOWED} allowed\n" + self.describe())


class SecuredRestartChecks(RestartChecks):
    """The secured deployment, where DDS Security's matching may make SECURED_BAD_ALLOWED cycles go wrong."""

    DEPLOYMENT = "local.yaml"
    BAD_ALLOWED = SECURED_BAD_ALLOWED


# One class per station and deployment: ctest runs each by its name (tests/integration/CMakeLists.txt).
RestartMaster = lh.case_class("RestartMaster", (RestartChecks, unittest.TestCase), STATION="master")
RestartMapper = lh.case_class("RestartMapper", (RestartChecks, unittest.TestCase), STATION="mapper")
RestartSlave = lh.case_class("RestartSlave", (RestartChecks, unittest.TestCase), STATION="slave")
RestartMasterSecured = lh.case_class("RestartMasterSecured", (SecuredRestartChecks, unittest.TestCase), STATION="master")
RestartMapperSecured = lh.case_class("RestartMapperSecured", (SecuredRestartChecks, unittest.TestCase), STATION="mapper")
RestartSlaveSecured = lh.case_class("RestartSlaveSecured", (SecuredRestartChecks, unittest.TestCase), STATION="slave")


class RestartMapperSharedMemory(RestartChecks, unittest.TestCase):
    """The shared-memory profile with the transport layer's restart-safe participant ids."""

    STATION = "mapper"
    PROFILE = "teleop_participant"
    # On shared memory a mapper's restart sometimes stalls the others' streams at the recorder for
    # about a second (4 of 50 cycles in bench/results/restart.md, docs/restart_recovery.md; the
    # shipped UDPv4 transport: none, and its classes allow none). One of the five may; two or more
    # fail, as restarts that disturb the others as a rule would.
    OTHERS_BAD_ALLOWED = 1

    def test_new_ports_fresh_to_every_writer(self):
        seen = [c for c in self.cycles if c["new_ports"]]
        self.assertEqual(len(seen), len(self.cycles), "the sampler saw no shared-memory ports of a restarted mapper\n"
                         + self.describe())
        reused = [c["cycle"] for c in self.cycles if c["port_reused"]]
        self.assertEqual(reused, [], "a restarted mapper listened on the killed process's port numbers\n" + self.describe())
        stale = [(c["cycle"], c["stale_writers"]) for c in self.cycles if c["stale_writers"]]
        self.assertEqual(stale, [], "live processes still mapped a removed segment of the new mapper's ports\n"
                         + self.describe())


if __name__ == "__main__":
    lh.unittest_main()
