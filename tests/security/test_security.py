#!/usr/bin/python3
"""DDS Security of the secured default deployment (config/deployments/local.yaml), with the real
station processes (docs/security.md, "Tests").

CredentialErrors: broken credentials stop teleop-slave at start-up, exit code 1, with a message
naming the file and the reason (the checks run before the participant is created). Among them:
a governance validly re-signed with the permissions CA's key but weaker than the deployment's
protection (unauthenticated participants allowed, join access control off, a protection kind
NONE); one CA as identity and permissions CA; a CA private key in the station's PKI folder; a
revoked certificate; a CRL that is missing, expired or not issued by the identity CA.
AccessControl: with a secured slave station and mapper running, an uncredentialed participant
(local_open.yaml widened to every interface, tests/security/intruder_open_network.yaml, on the
same domain) and permitted identities writing topics their role may not
write get nothing in and nothing out: their writers match no reader or are refused by Fast DDS,
and the stations report the same state and 0 received samples afterwards. A positive control
(the observer identity reading) shows the streams were there to be read. The viewer identity
(teleop-view) reads the joint states, the Cartesian command and Status, and nothing else.

Environment (tests/security/CMakeLists.txt): TELEOP_BIN_DIR (teleop-slave, ...), TELEOP_PROBE
(security_probe), TELEOP_SOURCE_DIR, TELEOP_PKI_DIR (the build tree's development PKI),
TELEOP_SECURITY_DOMAIN (moved by TELEOP_TEST_DOMAIN_OFFSET); TELEOP_PKI_CA_DIR, the development
PKI's CA folder (default: TELEOP_PKI_DIR + "_ca", as make_pki.sh makes it).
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
PKI = os.environ["TELEOP_PKI_DIR"]
CA_DIR = os.environ.get("TELEOP_PKI_CA_DIR") or os.path.normpath(PKI) + "_ca"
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
        self.ca = os.path.join(self.tmp, "pki_ca")  # the CA folder beside it, as make_pki.sh makes it
        shutil.copytree(CA_DIR, self.ca)
        self.slave = os.path.join(self.pki, "identities", "slave")

    def tearDown(self):
        shutil.rmtree(self.tmp, ignore_errors=True)

    def start_slave(self, config=SECURED):
        """teleop-slave with the broken PKI; it must stop by itself at start-up."""
        try:
            r = run([os.path.join(BIN, "teleop-slave"), "--config", config, "--pki-dir", self.pki,
                     "--domain-id", str(DOMAIN)], timeout=8)
        except subprocess.TimeoutExpired:
            self.fail("teleop-slave started (it ran for 8 s) instead of refusing the PKI")
        self.assertEqual(r.returncode, 1, f"teleop-slave should refuse to start:\n{r.stdout}\n{r.stderr}")
        return r.stdout + r.stderr

    def assertSlaveRefuses(self, *expected):
        """teleop-slave with the broken PKI stops at start-up, its message naming each of `expected`
        (the file at fault, the reason)."""
        out = self.start_slave()
        for text in expected:
            self.assertIn(text, out)

    def assertStarts(self, config=SECURED):
        p = subprocess.Popen([os.path.join(BIN, "teleop-slave"), "--config", config, "--pki-dir", self.pki,
                              "--domain-id", str(DOMAIN)], stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
        time.sleep(2.0)
        running = p.poll() is None
        if running:
            p.send_signal(signal.SIGINT)
        out, _ = p.communicate(timeout=20)
        self.assertTrue(running, "teleop-slave exited at start-up:\n" + out)
        self.assertNotIn("start-up failed", out)

    def ca_key(self, name):
        """identity_ca or permissions_ca, in the CA folder: (certificate, key) paths."""
        return os.path.join(self.ca, name + ".pem"), os.path.join(self.ca, name + ".key")

    def resign_governance(self, change):
        """The governance XML changed by `change`, signed validly with the permissions CA's key (what
        someone holding that key can do)."""
        xml = os.path.join(self.pki, "governance.xml")
        with open(xml, encoding="utf-8") as f:
            text = change(f.read())
        with open(xml, "w", encoding="utf-8") as f:
            f.write(text)
        out = os.path.join(self.pki, "governance.p7s")
        self.sign(xml, out, "permissions_ca")
        return out

    def make_crl(self, ca_name, *extra):
        """A CRL of the CA folder's `ca_name` CA (revoking nothing new), written over the PKI's."""
        cert, key = self.ca_key(ca_name)
        work = os.path.join(self.tmp, "crl_" + ca_name)
        os.makedirs(work, exist_ok=True)
        open(os.path.join(work, "index.txt"), "w").close()
        with open(os.path.join(work, "crlnumber"), "w", encoding="utf-8") as f:
            f.write("2000\n")
        with open(os.path.join(work, "ca.cnf"), "w", encoding="utf-8") as f:
            f.write(f"[ca]\ndefault_ca=d\n[d]\ndatabase={work}/index.txt\ncrlnumber={work}/crlnumber\n"
                    f"certificate={cert}\nprivate_key={key}\ndefault_md=sha256\ndefault_crl_days=30\n")
        crl = os.path.join(self.pki, "identity_crl.pem")
        openssl("ca", "-config", os.path.join(work, "ca.cnf"), "-gencrl", "-out", crl, *extra)
        return crl

    def sign(self, xml, out, ca_name):
        cert, key = self.ca_key(ca_name)
        openssl("smime", "-sign", "-text", "-in", xml, "-out", out, "-signer", cert, "-inkey", key)

    def test_valid_pki_is_accepted_by_the_checks(self):
        # Control: the unbroken copy passes (the station is stopped after it started).
        self.assertStarts()

    def test_tampered_permissions(self):
        path = os.path.join(self.slave, "permissions.p7s")
        with open(path, encoding="utf-8") as f:
            text = f.read()
        # Grant the slave the operator commands too: the signature no longer matches.
        text = text.replace("<topic>teleop/slave/cartesian_command</topic>",
                            "<topic>teleop/slave/cartesian_command</topic><topic>teleop/operator/command</topic>", 1)
        with open(path, "w", encoding="utf-8") as f:
            f.write(text)
        self.assertSlaveRefuses(path, "signature does not verify")

    def test_permissions_signed_by_another_ca(self):
        path = os.path.join(self.slave, "permissions.p7s")
        # Signed by the identity CA instead of the permissions CA.
        self.sign(os.path.join(self.slave, "permissions.xml"), path, "identity_ca")
        self.assertSlaveRefuses(path, "another CA signed it")

    def test_tampered_governance(self):
        path = os.path.join(self.pki, "governance.p7s")
        with open(path, encoding="utf-8") as f:
            text = f.read()
        with open(path, "w", encoding="utf-8") as f:
            f.write(text.replace("<data_protection_kind>ENCRYPT", "<data_protection_kind>NONE", 1))
        self.assertSlaveRefuses(path, "signature does not verify")

    def test_expired_certificate(self):
        cert = os.path.join(self.slave, "cert.pem")
        ca = os.path.join(self.ca, "identity_ca")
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
        self.assertSlaveRefuses(cert, "expired on")

    def test_key_does_not_match_certificate(self):
        key = os.path.join(self.slave, "key.pem")
        shutil.copyfile(os.path.join(self.pki, "identities", "master", "key.pem"), key)
        os.chmod(key, 0o600)
        self.assertSlaveRefuses(key, "does not match certificate")

    def test_permissions_for_another_subject(self):
        path = os.path.join(self.slave, "permissions.p7s")
        shutil.copyfile(os.path.join(self.pki, "identities", "master", "permissions.p7s"), path)
        self.assertSlaveRefuses(path, "is for another subject", "CN=master,O=teleop")

    def test_key_readable_by_others(self):
        key = os.path.join(self.slave, "key.pem")
        os.chmod(key, 0o644)
        self.assertSlaveRefuses(key, "accessible by group or others")

    def test_missing_certificate(self):
        cert = os.path.join(self.slave, "cert.pem")
        os.remove(cert)
        self.assertSlaveRefuses(cert, "does not exist")

    # --- a governance weaker than the deployment's protection (issue 21, item 1) ---------------
    # Each is signed validly by the permissions CA: the signature check alone accepted them.

    def assertGovernanceRefused(self, edit, *expected):
        """The governance changed by `edit` (text -> text) and re-signed validly: the slave stops,
        naming the file and each of `expected`."""
        self.assertSlaveRefuses(self.resign_governance(edit), *expected)

    def test_governance_allowing_unauthenticated_participants(self):
        self.assertGovernanceRefused(lambda t: t.replace(
            "<allow_unauthenticated_participants>false", "<allow_unauthenticated_participants>true"),
            "allow_unauthenticated_participants is true, expected false")

    def test_governance_without_join_access_control(self):
        self.assertGovernanceRefused(lambda t: t.replace(
            "<enable_join_access_control>true", "<enable_join_access_control>false"),
            "enable_join_access_control is false, expected true")

    def test_governance_protecting_data_less_than_encrypt(self):
        self.assertGovernanceRefused(lambda t: t.replace(
            "<data_protection_kind>ENCRYPT", "<data_protection_kind>NONE"),
            "data_protection_kind is NONE, expected ENCRYPT or stronger", "transport.security.protection: encrypt")

    def test_governance_open_in_every_way(self):
        # The case: unauthenticated participants, no join control, every protection NONE.
        def open_up(t):
            for tag in ("discovery_protection_kind", "liveliness_protection_kind", "metadata_protection_kind",
                        "data_protection_kind"):
                t = t.replace(f"<{tag}>ENCRYPT", f"<{tag}>NONE")
            for tag in ("enable_read_access_control", "enable_write_access_control"):
                t = t.replace(f"<{tag}>true", f"<{tag}>false")
            return t.replace("<allow_unauthenticated_participants>false", "<allow_unauthenticated_participants>true")\
                .replace("<enable_join_access_control>true", "<enable_join_access_control>false")
        self.assertGovernanceRefused(open_up, "expected false")

    def test_governance_without_read_access_control(self):
        self.assertGovernanceRefused(lambda t: t.replace(
            "<enable_read_access_control>true", "<enable_read_access_control>false"),
            "enable_read_access_control is false, expected true")

    # --- one CA for both roles, CA keys on the station ----------------------------------------

    def shared_ca(self):
        """The identity CA as permissions CA too: governance and permissions signed by it."""
        shutil.copyfile(os.path.join(self.pki, "identity_ca.pem"), os.path.join(self.pki, "permissions_ca.pem"))
        self.sign(os.path.join(self.pki, "governance.xml"), os.path.join(self.pki, "governance.p7s"), "identity_ca")
        self.sign(os.path.join(self.slave, "permissions.xml"), os.path.join(self.slave, "permissions.p7s"),
                  "identity_ca")

    def test_one_ca_for_identities_and_permissions(self):
        self.shared_ca()
        self.assertSlaveRefuses(os.path.join(self.pki, "permissions_ca.pem"), "is the identity CA", "allow_shared_ca")

    def test_one_ca_is_accepted_when_the_deployment_says_so(self):
        self.shared_ca()
        config = os.path.join(self.tmp, "shared_ca.yaml")
        with open(config, "w", encoding="utf-8") as f:
            f.write(f"base: {SECURED}\ntransport:\n  security:\n    allow_shared_ca: true\n")
        self.assertStarts(config)

    def test_ca_private_key_in_the_pki_folder(self):
        for name in ("identity_ca", "permissions_ca"):
            with self.subTest(name):
                leaked = os.path.join(self.pki, name + ".key")
                shutil.copyfile(self.ca_key(name)[1], leaked)
                self.assertSlaveRefuses(leaked, "holds the private key of the " + name.replace("_ca", " CA"))
                os.remove(leaked)

    def test_ca_private_key_under_another_name_in_an_identity_folder(self):
        leaked = os.path.join(self.pki, "identities", "master", "backup.pem")
        shutil.copyfile(self.ca_key("identity_ca")[1], leaked)
        self.assertSlaveRefuses(leaked, "private key of the identity CA")

    # --- revocation (issue 21, item 2) ---------------------------------------------------------

    def test_revoked_certificate(self):
        old = os.path.join(self.tmp, "old_slave")
        shutil.copytree(self.slave, old)
        r = run([os.path.join(SOURCE, "deploy", "security", "make_pki.sh"), self.pki, "--deployment", SECURED,
                 "--ca-dir", self.ca, "--revoke", "slave"])
        self.assertEqual(r.returncode, 0, r.stderr)
        for f in ("cert.pem", "key.pem", "permissions.p7s"):
            shutil.copy2(os.path.join(old, f), os.path.join(self.slave, f))
        self.assertSlaveRefuses(os.path.join(self.slave, "cert.pem"), "is revoked by the identity CRL",
                                os.path.join(self.pki, "identity_crl.pem"))

    def test_missing_crl(self):
        crl = os.path.join(self.pki, "identity_crl.pem")
        os.remove(crl)
        self.assertSlaveRefuses(crl, "does not exist")

    def test_crl_of_another_ca(self):
        crl = self.make_crl("permissions_ca")
        self.assertSlaveRefuses(crl, "was not issued by the identity CA")

    def test_expired_crl(self):
        crl = self.make_crl("identity_ca", "-crl_lastupdate", "20250101000000Z", "-crl_nextupdate", "20250201000000Z")
        self.assertSlaveRefuses(crl, "expired on")

    def test_crl_not_signed_by_the_identity_ca(self):
        # The identity CA's name, another key: a forged CRL (e.g. one that revokes nothing).
        forger = os.path.join(self.tmp, "forger")
        os.makedirs(forger)
        key = os.path.join(forger, "identity_ca.key")
        openssl("ecparam", "-name", "prime256v1", "-genkey", "-noout", "-out", key)
        openssl("req", "-new", "-x509", "-key", key, "-out", os.path.join(forger, "identity_ca.pem"), "-days", "30",
                "-subj", "/O=teleop/CN=teleop identity CA")
        self.ca = forger
        crl = self.make_crl("identity_ca")
        self.assertSlaveRefuses(crl, "signature does not verify with the identity CA")


class AccessControl(unittest.TestCase):
    """A secured slave and mapper on a private domain; intruders and unpermitted identities."""

    @classmethod
    def setUpClass(cls):
        cls.procs = []
        for exe in ("teleop-slave", "teleop-mapper"):
            cls.procs.append(subprocess.Popen(
                [os.path.join(BIN, exe), "--config", SECURED, "--pki-dir", PKI, "--domain-id", str(DOMAIN)],
                stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL))
        # As assertStationsUnchanged: a fresh teleopctl's handshake with a station now and then
        # never completes (docs/security.md, "Known problems"): ask again, each time a new participant.
        cls.before = cls.status(wait_s=4.0)
        for _ in range(2):
            if all(station in cls.before for station in ("slave", "mapper")):
                break
            cls.before = {**cls.status(wait_s=4.0), **cls.before}

    @classmethod
    def tearDownClass(cls):
        for p in cls.procs:
            process_stop.stop_process(p.pid, 20, signal.SIGINT, p)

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
        # A fresh teleopctl runs a handshake with each station; Fast DDS 2.9.1 now and then never
        # completes one (docs/security.md, "Known problems"): ask again, each time a new participant.
        after = self.status()
        for _ in range(2):
            if all(station in after for station in ("slave", "mapper")):
                break
            after = {**self.status(), **after}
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

    def test_viewer_reads_only_what_it_draws(self):
        # teleop-view's identity: the joint states, the commanded target, Status; not the operator's
        # commands (issue 21, item 8).
        out = self.probe(SECURED, "viewer", [], read=True)
        self.assertTrue(out["secured"])
        for topic in ("master_joint_state", "slave_joint_state", "cartesian_command", "status"):
            self.assertTrue(out["read"][topic]["created"], f"viewer may read {topic}: {out}")
        self.assertGreater(out["read"]["slave_joint_state"]["received"], 0, out)
        self.assertGreater(out["read"]["status"]["received"], 0, out)
        self.assertFalse(out["read"]["operator_command"]["created"], f"viewer read operator commands: {out}")
        self.assertIn("cannot create a DataReader", out["read"]["operator_command"]["refused"])

    def test_viewer_writes_nothing(self):
        out = self.probe(SECURED, "viewer", ["operator_command", "cartesian_command", "status"], seconds=1.0)
        for topic in ("operator_command", "cartesian_command", "status"):
            self.assertFalse(out["write"][topic]["created"], f"viewer was allowed to write {topic}")
        self.assertStationsUnchanged()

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
