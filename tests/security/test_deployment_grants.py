#!/usr/bin/python3
"""What the shipped deployments' PKIs grant (docs/security.md; issue 21, item 4).

- Every secured deployment file (config/deployments/*.yaml, deploy/hosts/*/deployment.yaml)
  either is a production deployment -- its permissions grant only its own transport.domain_id,
  and only the system's stations and tools (master, mapper, slave, console, observer, viewer) --
  or says `transport.security.purpose: development`; the two-host and host deployments are
  production, local.yaml, netns and bench_growth are development.
- make_pki.sh refuses a production deployment whose `domains` range is wider than its domain.
- A PKI made by make_pki.sh for two_host_mapper_on_master.yaml grants domain 42 alone in the
  governance and in every identity's permissions, and has no benchmark identities.

Environment: TELEOP_SOURCE_DIR. No DDS.
"""
import glob
import os
import re
import shutil
import subprocess
import sys
import tempfile
import unittest

SOURCE = os.environ["TELEOP_SOURCE_DIR"]
sys.path.insert(0, os.path.join(SOURCE, "deploy"))
import deployment_file  # noqa: E402

DOCS = os.path.join(SOURCE, "deploy", "security", "pki_documents.py")
MAKE_PKI = os.path.join(SOURCE, "deploy", "security", "make_pki.sh")
STATIONS = {"master", "mapper", "slave", "console", "observer", "viewer"}
PRODUCTION = ["config/deployments/two_host_mapper_on_master.yaml", "config/deployments/two_host_mapper_on_slave.yaml",
              "deploy/hosts/master_host/deployment.yaml", "deploy/hosts/slave_host/deployment.yaml",
              "deploy/hosts/console_host/deployment.yaml"]
DEVELOPMENT = ["config/deployments/local.yaml", "config/deployments/netns_mapper_on_master.yaml",
               "config/deployments/bench_growth.yaml"]


def from_repository(path):
    """deploy/hosts files name their base as installed (/opt/teleop/config/...)."""
    prefix = "/opt/teleop/config/"
    return os.path.join(SOURCE, "config", path[len(prefix):]) if path.startswith(prefix) else path


class DeploymentGrants(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.tmp = tempfile.mkdtemp(prefix="teleop_grants_")

    @classmethod
    def tearDownClass(cls):
        shutil.rmtree(cls.tmp, ignore_errors=True)

    def readable_copy(self, relative):
        """The file itself, or for a host file a copy whose base points into the repository."""
        path = os.path.join(SOURCE, relative)
        with open(path, encoding="utf-8") as f:
            text = f.read()
        if "/opt/teleop/config/" not in text:
            return path
        copy = os.path.join(self.tmp, relative.replace("/", "_"))
        with open(copy, "w", encoding="utf-8") as f:
            f.write(text.replace("/opt/teleop/config/", os.path.join(SOURCE, "config") + "/"))
        return copy

    def plan(self, path):
        r = subprocess.run(["/usr/bin/python3", DOCS, "plan", path], capture_output=True, text=True)
        self.assertEqual(r.returncode, 0, f"{path}: {r.stderr}")
        plan = {}
        for line in r.stdout.splitlines():
            key, _, rest = line.partition(" ")
            plan.setdefault(key, []).append(rest)
        return plan

    def secured(self):
        files = sorted(glob.glob(os.path.join(SOURCE, "config", "deployments", "*.yaml")) +
                       glob.glob(os.path.join(SOURCE, "deploy", "hosts", "*", "deployment.yaml")))
        for path in files:
            relative = os.path.relpath(path, SOURCE)
            copy = self.readable_copy(relative)
            security = deployment_file.load(copy, from_repository).get("transport", {}).get("security")
            if isinstance(security, dict):
                yield relative, copy

    def test_every_secured_deployment_is_production_or_says_development(self):
        seen = set()
        for relative, path in self.secured():
            seen.add(relative)
            with self.subTest(relative):
                plan = self.plan(path)
                purpose = plan.get("purpose", ["production"])[0]
                domain_id = deployment_file.load(path, from_repository)["transport"]["domain_id"]
                first, last = (int(v) for v in plan["domains"][0].split())
                identities = {line.split()[0] for line in plan.get("identity", [])}
                if relative in DEVELOPMENT:
                    self.assertEqual(purpose, "development", f"{relative} must say purpose: development")
                    continue
                self.assertIn(relative, PRODUCTION + ["config/deployments/netns_mapper_on_slave.yaml",
                                                      "config/deployments/local_kinematic.yaml",
                                                      "config/deployments/local_titan_wire.yaml",
                                                      "config/deployments/local_wam_wire.yaml",
                                                      "config/deployments/local_force_feedback.yaml"],
                              f"{relative}: a new secured deployment: add it to this test's lists")
                if purpose == "development":
                    continue  # built on a development deployment (netns_mapper_on_slave, local_kinematic, local_*_wire,
                    # local_force_feedback)
                self.assertEqual((first, last), (domain_id, domain_id),
                                 f"{relative}: a production PKI grants only its own domain {domain_id}")
                self.assertLessEqual(identities, STATIONS, f"{relative}: identities beyond the system's stations")
        for relative in PRODUCTION + DEVELOPMENT:
            self.assertIn(relative, seen)

    def test_production_examples_are_production(self):
        for relative in PRODUCTION:
            with self.subTest(relative):
                plan = self.plan(self.readable_copy(relative))
                self.assertEqual(plan.get("purpose", ["?"])[0], "production", relative)

    def test_make_pki_refuses_a_wide_grant_in_production(self):
        wide = os.path.join(self.tmp, "wide.yaml")
        with open(wide, "w", encoding="utf-8") as f:
            f.write(f"base: {os.path.join(SOURCE, 'config', 'deployments', 'two_host_mapper_on_master.yaml')}\n"
                    "transport:\n  security:\n    domains: [0, 232]\n")
        r = subprocess.run([MAKE_PKI, os.path.join(self.tmp, "wide_pki"), "--deployment", wide],
                           capture_output=True, text=True, timeout=120)
        self.assertNotEqual(r.returncode, 0, "make_pki.sh made a production PKI granting domains 0..232")
        self.assertIn("transport.security.domains", r.stderr)
        self.assertIn("production", r.stderr)

    def test_two_host_pki_grants_domain_42_only(self):
        pki = os.path.join(self.tmp, "two_host")
        r = subprocess.run([MAKE_PKI, pki, "--deployment",
                            os.path.join(SOURCE, "config", "deployments", "two_host_mapper_on_master.yaml")],
                           capture_output=True, text=True, timeout=120)
        self.assertEqual(r.returncode, 0, r.stderr)
        documents = [os.path.join(pki, "governance.xml")] + glob.glob(os.path.join(pki, "identities", "*",
                                                                                   "permissions.xml"))
        names = {os.path.basename(os.path.dirname(p)) for p in documents[1:]}
        self.assertEqual(names, STATIONS)
        for document in documents:
            with open(document, encoding="utf-8") as f:
                text = f.read()
            ranges = re.findall(r"<min>(\d+)</min><max>(\d+)</max>", text)
            self.assertTrue(ranges, document)
            self.assertEqual(set(ranges), {("42", "42")}, f"{document} grants {ranges}")


if __name__ == "__main__":
    unittest.main()
