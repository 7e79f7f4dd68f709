#!/usr/bin/python3
"""Permissions validity in every time zone (docs/security.md; issue 21, item 3).

DDS Security permissions give <validity> in UTC; Fast DDS 2.9.1 reads the dates with mktime,
in the process's local time zone, unless the transport makes the process UTC first. A PKI of
local.yaml is made now in a temporary folder, and the slave's permissions are re-signed with a
validity of one hour either side of now: read in any zone other than UTC, the dates move by
the zone's offset (-11 h .. +14 h here) and the grant is either not valid yet or expired.

For each zone (west and east of UTC, and a half-hour one), with TZ set for every process: a
teleop-slave starts with those permissions (its own check and Fast DDS's local validation), and
an observer in the same zone reads its joint states (Fast DDS's validation of the remote
slave's permissions).

Environment (tests/security/CMakeLists.txt): TELEOP_BIN_DIR, TELEOP_PROBE, TELEOP_SOURCE_DIR,
TELEOP_TZ_DOMAIN (moved by TELEOP_TEST_DOMAIN_OFFSET). Exits 77 when the zone files are missing.
"""
import datetime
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
DOMAIN = (int(os.environ["TELEOP_TZ_DOMAIN"]) + int(os.environ.get("TELEOP_TEST_DOMAIN_OFFSET", "0"))) % 233
SECURED = os.path.join(SOURCE, "config", "deployments", "local.yaml")
ZONES = ["America/New_York", "Pacific/Kiritimati", "Asia/Kolkata", "UTC", "Pacific/Pago_Pago"]


def run(args, **kw):
    r = subprocess.run(args, capture_output=True, text=True, timeout=120, **kw)
    if r.returncode != 0:
        raise AssertionError(f"{args[0]} failed:\n{r.stdout}\n{r.stderr}")
    return r


class TimeZones(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.tmp = tempfile.mkdtemp(prefix="teleop_tz_")
        cls.pki = os.path.join(cls.tmp, "pki")
        ca = os.path.join(cls.tmp, "pki_ca")
        run([os.path.join(SOURCE, "deploy", "security", "make_pki.sh"), cls.pki, "--deployment", SECURED])
        # The slave's grant: valid from one hour ago to one hour ahead (UTC), signed as make_pki does.
        slave = os.path.join(cls.pki, "identities", "slave")
        now = datetime.datetime.now(datetime.timezone.utc).replace(microsecond=0, tzinfo=None)
        subject = run(["openssl", "x509", "-in", os.path.join(slave, "cert.pem"), "-noout", "-subject", "-nameopt",
                       "RFC2253"]).stdout.strip().split("=", 1)[1]
        xml = os.path.join(slave, "permissions.xml")
        run(["/usr/bin/python3", os.path.join(SOURCE, "deploy", "security", "pki_documents.py"), "permissions", SECURED,
             "slave", subject, (now - datetime.timedelta(hours=1)).isoformat(),
             (now + datetime.timedelta(hours=1)).isoformat(), xml])
        # make_pki.sh of 7c72586 left the permissions CA key in the station folder; now it is in the CA folder.
        key = os.path.join(ca, "permissions_ca.key")
        if not os.path.exists(key):
            key = os.path.join(cls.pki, "permissions_ca.key")
        run(["openssl", "smime", "-sign", "-text", "-in", xml, "-out", os.path.join(slave, "permissions.p7s"),
             "-signer", os.path.join(cls.pki, "permissions_ca.pem"), "-inkey", key])

    @classmethod
    def tearDownClass(cls):
        shutil.rmtree(cls.tmp, ignore_errors=True)

    def test_slave_starts_and_is_read_in_every_zone(self):
        for zone in ZONES:
            with self.subTest(zone=zone):
                env = dict(os.environ, TZ=zone)
                slave = subprocess.Popen([os.path.join(BIN, "teleop-slave"), "--config", SECURED, "--pki-dir",
                                          self.pki, "--domain-id", str(DOMAIN)], env=env,
                                         stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
                try:
                    probe = subprocess.run([PROBE, "--config", SECURED, "--name", "observer", "--domain-id",
                                            str(DOMAIN), "--pki-dir", self.pki, "--read", "--seconds", "6"],
                                           env=env, capture_output=True, text=True, timeout=60)
                    alive = slave.poll() is None
                finally:
                    if slave.poll() is None:
                        slave.send_signal(signal.SIGINT)
                    try:
                        out, _ = slave.communicate(timeout=20)
                    except subprocess.TimeoutExpired:
                        slave.kill()
                        out, _ = slave.communicate()
                self.assertTrue(alive, f"TZ={zone}: teleop-slave did not start:\n{out[-2000:]}")
                self.assertEqual(probe.returncode, 0, f"TZ={zone}: {probe.stderr}")
                report = json.loads(probe.stdout.strip().splitlines()[-1])
                self.assertGreater(report["read"]["slave_joint_state"]["received"], 0,
                                   f"TZ={zone}: the observer read nothing from the slave: {report}")


if __name__ == "__main__":
    if not all(os.path.exists(os.path.join("/usr/share/zoneinfo", z)) for z in ZONES):
        print("SKIP: time zone files missing (apt-get install tzdata)")
        sys.exit(77)
    unittest.main()
