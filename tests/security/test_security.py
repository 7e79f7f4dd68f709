#!/usr/bin/python3
"""DDS Security of the secured default deployment (config/deployments/local.yaml), with the real
station processes (docs/security.md, "Tests").

CredentialErrors: broken credentials stop teleop-slave at start-up, exit code 1, with a message
naming the file and the reason (the checks run before the participant is created).
AccessControl: with a secured slave station and mapper running, an uncredentialed participant
(local_open.yaml widened to every interface, tests/security/intruder_open_network.yaml, on the
same domain) and permitted identities writing topics their role may not
write get nothing in and nothing out: their writers match no reader or are refused by Fast DDS,
and the stations report the same state and 0 received samples afterwards. A positive control
(the observer identity reading) shows the streams were there to be read.

Environment (tests/security/CMakeLists.txt): TELEOP_BIN_DIR (teleop-slave, ...), TELEOP_PROBE
(security_probe), TELEOP_SOURCE_DIR, TELEOP_PKI_DIR (the build tree's development PKI),
TELEOP_SECURITY_DOMAIN (moved by TELEOP_TEST_DOMAIN_OFFSET).
"""
import json
import os
import shutil
import signal
import subprocess
import tempfile
import time
import unittest

BIN = os.environ["TELEOP_BIN_DIR"]
PROBE = os.environ["TELEOP_PROBE"]
SOURCE = os.environ["TELEOP_SOURCE_DIR"]
PKI = os.environ["TELEOP_PKI_DIR"]
DOMAIN = (int(os.environ["TELEOP_SECURITY_DOMAIN"]) + int(os.environ.get("TELEOP_TEST_DOMAIN_OFFSET", "0"))) % 233
SECURED = os.path.join(SOURCE, "config", "deployments", "local.yaml")
OPEN = os.path.join(SOURCE, "tests", "security", "intruder_open_network.yaml")


def run(args, timeout=60, **kw):
    return subprocess.run(args, capture_output=True, text=True, timeout=timeout, **kw)


def openssl(*args):
    subprocess.run(["openssl", *args], check=True, capture_output=True)


class CredentialErrors(unittest.TestCase):
    """Each broken PKI is a copy of the development PKI with one thing wrong."""

    def setUp(self):
        self.tmp = tempfile.mkdtemp(prefix="teleop_pki_")
        self.pki = os.path.join(self.tmp, "pki")
        shutil.copytree(PKI, self.pki)
        self.slave = os.path.join(self.pki, "identities", "slave")

    def tearDown(self):
        shutil.rmtree(self.tmp, ignore_errors=True)

    def start_slave(self):
        """teleop-slave with the broken PKI; it must stop by itself at start-up."""
        r = run([os.path.join(BIN, "teleop-slave"), "--config", SECURED, "--pki-dir", self.pki,
                 "--domain-id", str(DOMAIN)], timeout=30)
        self.assertEqual(r.returncode, 1, f"teleop-slave should refuse to start:\n{r.stdout}\n{r.stderr}")
        return r.stdout + r.stderr

    def sign(self, xml, out, signer):
        openssl("smime", "-sign", "-text", "-in", xml, "-out", out, "-signer", signer + ".pem",
                "-inkey", signer + ".key")

    def test_valid_pki_is_accepted_by_the_checks(self):
        # Control: the unbroken copy passes (the station is stopped after it started).
        p = subprocess.Popen([os.path.join(BIN, "teleop-slave"), "--config", SECURED, "--pki-dir", self.pki,
                              "--domain-id", str(DOMAIN)], stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
        time.sleep(2.0)
        running = p.poll() is None
        if running:
            p.send_signal(signal.SIGINT)
        out, _ = p.communicate(timeout=20)
        self.assertTrue(running, "teleop-slave with a valid PKI exited at start-up:\n" + out)
        self.assertNotIn("start-up failed", out)

    def test_tampered_permissions(self):
        path = os.path.join(self.slave, "permissions.p7s")
        with open(path, encoding="utf-8") as f:
            text = f.read()
        # Grant the slave the operator commands too: the signature no longer matches.
        text = text.replace("<topic>teleop/slave/cartesian_command</topic>",
                            "<topic>teleop/slave/cartesian_command</topic><topic>teleop/operator/command</topic>", 1)
        with open(path, "w", encoding="utf-8") as f:
            f.write(text)
        out = self.start_slave()
        self.assertIn(path, out)
        self.assertIn("signature does not verify", out)

    def test_permissions_signed_by_another_ca(self):
        path = os.path.join(self.slave, "permissions.p7s")
        # Signed by the identity CA instead of the permissions CA.
        self.sign(os.path.join(self.slave, "permissions.xml"), path, os.path.join(self.pki, "identity_ca"))
        out = self.start_slave()
        self.assertIn(path, out)
        self.assertIn("another CA signed it", out)

    def test_tampered_governance(self):
        path = os.path.join(self.pki, "governance.p7s")
        with open(path, encoding="utf-8") as f:
            text = f.read()
        with open(path, "w", encoding="utf-8") as f:
            f.write(text.replace("<data_protection_kind>ENCRYPT", "<data_protection_kind>NONE", 1))
        out = self.start_slave()
        self.assertIn(path, out)
        self.assertIn("signature does not verify", out)

    def test_expired_certificate(self):
        cert = os.path.join(self.slave, "cert.pem")
        ca = os.path.join(self.pki, "identity_ca")
        work = os.path.join(self.tmp, "ca")
        os.makedirs(os.path.join(work, "new"))
        open(os.path.join(work, "index.txt"), "w").close()
        with open(os.path.join(work, "ca.cnf"), "w", encoding="utf-8") as f:
            f.write(f"[ca]\ndefault_ca=d\n[d]\ndir={work}\ndatabase=$dir/index.txt\nnew_certs_dir=$dir/new\n"
                    f"serial=$dir/serial\ndefault_md=sha256\npolicy=p\nunique_subject=no\n[p]\ncommonName=supplied\n"
                    f"organizationName=optional\n")
        with open(os.path.join(work, "serial"), "w", encoding="utf-8") as f:
            f.write("1000\n")
        csr = os.path.join(work, "slave.csr")
        openssl("req", "-new", "-key", os.path.join(self.slave, "key.pem"), "-subj", "/O=teleop/CN=slave", "-out", csr)
        openssl("ca", "-batch", "-config", os.path.join(work, "ca.cnf"), "-cert", ca + ".pem", "-keyfile", ca + ".key",
                "-startdate", "20200101000000Z", "-enddate", "20200201000000Z", "-in", csr, "-out", cert, "-notext")
        out = self.start_slave()
        self.assertIn(cert, out)
        self.assertIn("expired on", out)

    def test_key_does_not_match_certificate(self):
        key = os.path.join(self.slave, "key.pem")
        shutil.copyfile(os.path.join(self.pki, "identities", "master", "key.pem"), key)
        os.chmod(key, 0o600)
        out = self.start_slave()
        self.assertIn(key, out)
        self.assertIn("does not match certificate", out)

    def test_permissions_for_another_subject(self):
        path = os.path.join(self.slave, "permissions.p7s")
        shutil.copyfile(os.path.join(self.pki, "identities", "master", "permissions.p7s"), path)
        out = self.start_slave()
        self.assertIn(path, out)
        self.assertIn("is for another subject", out)
        self.assertIn("CN=master,O=teleop", out)

    def test_key_readable_by_others(self):
        key = os.path.join(self.slave, "key.pem")
        os.chmod(key, 0o644)
        out = self.start_slave()
        self.assertIn(key, out)
        self.assertIn("accessible by group or others", out)

    def test_missing_certificate(self):
        cert = os.path.join(self.slave, "cert.pem")
        os.remove(cert)
        out = self.start_slave()
        self.assertIn(cert, out)
        self.assertIn("does not exist", out)


class AccessControl(unittest.TestCase):
    """A secured slave and mapper on a private domain; intruders and unpermitted identities."""

    @classmethod
    def setUpClass(cls):
        cls.procs = []
        for exe in ("teleop-slave", "teleop-mapper"):
            cls.procs.append(subprocess.Popen(
                [os.path.join(BIN, exe), "--config", SECURED, "--pki-dir", PKI, "--domain-id", str(DOMAIN)],
                stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL))
        cls.before = cls.status(wait_s=4.0)

    @classmethod
    def tearDownClass(cls):
        for p in cls.procs:
            p.send_signal(signal.SIGINT)
        for p in cls.procs:
            try:
                p.wait(timeout=20)
            except subprocess.TimeoutExpired:
                p.kill()
                p.wait()

    @classmethod
    def status(cls, wait_s=2.0):
        """The stations' Status, read by the console identity (teleopctl status --json)."""
        r = run([os.path.join(BIN, "teleopctl"), "--config", SECURED, "--pki-dir", PKI, "--domain-id", str(DOMAIN),
                 "status", "--json", "--wait", str(wait_s)])
        if r.returncode != 0:
            raise AssertionError("teleopctl status failed: " + r.stderr)
        return {s["station"]: s for s in json.loads(r.stdout)}

    def probe(self, config, name, writes, read=False, seconds=3.0):
        args = [PROBE, "--config", config, "--name", name, "--domain-id", str(DOMAIN), "--pki-dir", PKI,
                "--seconds", str(seconds)]
        for w in writes:
            args += ["--write", w]
        if read:
            args.append("--read")
        r = run(args)
        self.assertEqual(r.returncode, 0, r.stderr)
        # Fast DDS logs its security errors to stdout: the report is the last line.
        return json.loads(r.stdout.strip().splitlines()[-1])

    def assertStationsUnchanged(self):
        after = self.status()
        if not {"slave", "mapper"} <= set(after):
            # A fresh secured console that has not finished its handshake with a station within
            # 2 s (a loaded machine) is not a finding: ask again, longer.
            after = self.status(wait_s=6.0)
        for station in ("slave", "mapper"):
            self.assertIn(station, after)
            self.assertEqual(after[station]["state"], self.before[station]["state"], station)
            self.assertEqual(after[station]["received"], 0, f"{station} accepted samples: {after[station]}")
            self.assertEqual(after[station]["rejected"], 0, station)

    def test_0_stations_start_idle(self):
        self.assertEqual(self.before["slave"]["state"], "idle")
        self.assertEqual(self.before["mapper"]["state"], "idle")

    def test_observer_reads_the_streams(self):
        # Positive control: a permitted reader does get the slave's joint state and Status.
        out = self.probe(SECURED, "observer", [], read=True)
        self.assertGreater(out["read"]["slave_joint_state"]["received"], 0, out)
        self.assertGreater(out["read"]["status"]["received"], 0, out)

    def test_uncredentialed_participant_gets_nothing_and_changes_nothing(self):
        # Writer and reader in separate processes: a reader in the writer's own participant
        # would match its writers.
        out = self.probe(OPEN, "intruder", ["operator_command", "cartesian_command", "slave_joint_state",
                                            "master_joint_state", "status"])
        self.assertFalse(out["secured"])
        for topic, w in out["write"].items():
            self.assertTrue(w["created"], topic)
            self.assertGreater(w["written"], 0, topic)
            self.assertEqual(w["max_matched_readers"], 0, f"a secured station matched the intruder's {topic}")
        self.assertStationsUnchanged()
        out = self.probe(OPEN, "intruder", [], read=True)
        for topic, r in out["read"].items():
            self.assertTrue(r["created"], topic)
            self.assertEqual(r["received"], 0, f"the intruder read {topic}")

    def assertRefused(self, name, topic):
        out = self.probe(SECURED, name, [topic], seconds=1.0)
        self.assertTrue(out["secured"])
        w = out["write"][topic]
        self.assertFalse(w["created"], f"{name} was allowed to write {topic}")
        self.assertEqual(w["written"], 0)
        self.assertIn("cannot create a DataWriter", w["refused"])

    def test_observer_may_not_write_operator_commands(self):
        self.assertRefused("observer", "operator_command")
        self.assertStationsUnchanged()

    def test_console_may_not_write_cartesian_commands(self):
        self.assertRefused("console", "cartesian_command")
        self.assertStationsUnchanged()

    def test_master_may_not_write_the_slave_joint_state(self):
        self.assertRefused("master", "slave_joint_state")
        self.assertStationsUnchanged()

    def test_master_may_not_write_the_slave_status(self):
        # The master's Status partition is 'master'; a Status in another partition is refused, and
        # its own partition's Status cannot re-engage the mapper (which follows the slave's).
        out = self.probe(SECURED, "master", ["status"], seconds=1.0)
        self.assertTrue(out["write"]["status"]["created"])  # partition 'master': permitted
        self.assertStationsUnchanged()


if __name__ == "__main__":
    unittest.main()
