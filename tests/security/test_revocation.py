#!/usr/bin/python3
"""Revocation with the real processes (docs/security.md, "Revocation"; issue 21, item 2).

A PKI of local.yaml is made in a temporary folder; a copy of its station folder is kept (the
certificates, keys, permissions and the CRL as they were), then `make_pki.sh --rotate` replaces
every identity's key and certificate and revokes the replaced ones in the CRL. Whoever kept the
old copy holds a certificate that is valid by its dates and was issued by the deployment's
identity CA, and a CRL that does not list it.

RevokedStation: a teleop-slave started with the pre-rotation copy (its own checks pass: its CRL
is the old one) is heard by no peer of the current PKI: readers of the mapper, observer and
viewer identities read none of its joint states and the console (teleopctl) sees no slave
Status; and the same old copy read as the observer gets nothing from a current slave. Control:
the slave with its current certificate is read by the same readers.

Environment (tests/security/CMakeLists.txt): TELEOP_BIN_DIR, TELEOP_PROBE, TELEOP_SOURCE_DIR,
TELEOP_REVOCATION_DOMAIN (moved by TELEOP_TEST_DOMAIN_OFFSET).
"""
import json
import os
import shutil
import signal
import subprocess
import sys
import tempfile
import time
import unittest

BIN = os.environ["TELEOP_BIN_DIR"]
PROBE = os.environ["TELEOP_PROBE"]
SOURCE = os.environ["TELEOP_SOURCE_DIR"]
sys.path.insert(0, os.path.join(SOURCE, "tools", "teleop_launch"))
import process_stop  # noqa: E402  (the one stop: signal, grace, SIGKILL)
DOMAIN = (int(os.environ["TELEOP_REVOCATION_DOMAIN"]) + int(os.environ.get("TELEOP_TEST_DOMAIN_OFFSET", "0"))) % 233
SECURED = os.path.join(SOURCE, "config", "deployments", "local.yaml")
MAKE_PKI = os.path.join(SOURCE, "deploy", "security", "make_pki.sh")
READ_S = 8.0  # each reader listens this long; secured matching takes about 1-2 s here


def make_pki(pki, *extra):
    r = subprocess.run([MAKE_PKI, pki, "--deployment", SECURED, *extra], capture_output=True, text=True, timeout=120)
    if r.returncode != 0:
        raise AssertionError(f"make_pki.sh failed:\n{r.stdout}\n{r.stderr}")


class RevokedStation(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.tmp = tempfile.mkdtemp(prefix="teleop_revocation_")
        cls.pki = os.path.join(cls.tmp, "pki")
        cls.old = os.path.join(cls.tmp, "old_pki")  # a station folder copied before the rotation
        make_pki(cls.pki)
        shutil.copytree(cls.pki, cls.old)
        make_pki(cls.pki, "--rotate")
        cls.procs = []

    @classmethod
    def tearDownClass(cls):
        shutil.rmtree(cls.tmp, ignore_errors=True)

    def tearDown(self):
        for p in self.procs:
            process_stop.stop_process(p.pid, 20, signal.SIGINT, p)
        self.procs = []

    def start(self, exe, pki):
        p = subprocess.Popen([os.path.join(BIN, exe), "--config", SECURED, "--pki-dir", pki, "--domain-id",
                              str(DOMAIN)], stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
        self.procs.append(p)
        return p

    def readers(self, pki, names):
        """Probes reading every topic with each identity of `names`, at once; their reports."""
        probes = {name: subprocess.Popen([PROBE, "--config", SECURED, "--name", name, "--domain-id", str(DOMAIN),
                                          "--pki-dir", pki, "--read", "--seconds", str(READ_S)],
                                         stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
                  for name in names}
        status = subprocess.run([os.path.join(BIN, "teleopctl"), "--config", SECURED, "--pki-dir", pki, "--domain-id",
                                 str(DOMAIN), "status", "--json", "--wait", str(READ_S)],
                                capture_output=True, text=True, timeout=60)
        reports = {}
        for name, p in probes.items():
            out, err = p.communicate(timeout=60)
            reports[name] = json.loads(out.strip().splitlines()[-1]) if p.returncode == 0 else err
        if status.returncode == 1 and "no station reported status" in status.stderr:
            return reports, set()
        self.assertEqual(status.returncode, 0, status.stderr)
        stations = {s["station"] for s in json.loads(status.stdout)}
        return reports, stations

    def report(self, reports, name):
        out = reports[name]
        self.assertIsInstance(out, dict, f"probe {name} did not run: {out}")
        return out

    def assertRunning(self, p, what):
        if p.poll() is not None:
            out, _ = p.communicate()
            self.fail(f"{what} exited ({p.returncode}):\n{out}")

    def test_current_slave_is_read_by_every_peer(self):
        # Control: the same set-up with the slave's current certificate. Five participants
        # handshaking at once on a loaded 2-core machine: now and then one pair stalls past the
        # listening time (docs/restart_recovery.md, "Open"), so a reader that heard nothing listens
        # once more with a new participant. The control's claim is that a current peer is read,
        # which a stalled first handshake does not refute; the revoked cases get no second try
        # (more listening only makes their "nothing" stronger).
        slave = self.start("teleop-slave", self.pki)
        time.sleep(1.0)
        names = ["mapper", "observer", "viewer"]
        reports, stations = self.readers(self.pki, names)
        unheard = [n for n in names if not isinstance(reports[n], dict)
                   or reports[n]["read"]["slave_joint_state"]["received"] == 0]
        if unheard or "slave" not in stations:
            print(f"control: {unheard or 'the console'} heard no slave in {READ_S} s; listening once more",
                  file=sys.stderr)
            again, stations_again = self.readers(self.pki, unheard or ["observer"])
            reports.update({n: again[n] for n in unheard})
            stations = stations | stations_again
        self.assertRunning(slave, "teleop-slave (current certificate)")
        for name in names:
            out = self.report(reports, name)
            self.assertGreater(out["read"]["slave_joint_state"]["received"], 0, f"{name}: {out}")
        self.assertIn("slave", stations)

    def test_revoked_slave_is_heard_by_no_peer(self):
        slave = self.start("teleop-slave", self.old)
        time.sleep(1.0)
        reports, stations = self.readers(self.pki, ["mapper", "observer", "viewer"])
        # It started (its own old CRL does not list it): the peers are what refuse it.
        self.assertRunning(slave, "teleop-slave (revoked certificate, old CRL)")
        for name in ("mapper", "observer"):
            out = self.report(reports, name)
            self.assertEqual(out["read"]["slave_joint_state"]["received"], 0,
                             f"the {name} identity read the revoked slave's joint states: {out}")
        self.assertNotIn("slave", stations, "the console read the revoked slave's Status")
        out = self.report(reports, "viewer")
        self.assertEqual(out["read"]["slave_joint_state"]["received"], 0,
                         f"the viewer identity read the revoked slave's joint states: {out}")

    def test_revoked_reader_gets_nothing(self):
        slave = self.start("teleop-slave", self.pki)
        time.sleep(1.0)
        reports, _ = self.readers(self.old, ["observer"])
        self.assertRunning(slave, "teleop-slave (current certificate)")
        out = self.report(reports, "observer")
        for topic in ("slave_joint_state", "status"):
            self.assertEqual(out["read"][topic]["received"], 0, f"the revoked observer read {topic}: {out}")


if __name__ == "__main__":
    unittest.main()
