#!/usr/bin/python3
"""Reads a deployment's transport.security section and writes the DDS Security documents.

Used by make_pki.sh (which does the openssl work); not meant to be run by hand.

  pki_documents.py plan DEPLOYMENT
      prints shell-safe lines "KEY VALUE..." describing what to make (docs/security.md)
  pki_documents.py governance DEPLOYMENT OUT.xml
  pki_documents.py permissions DEPLOYMENT NAME SUBJECT NOT_BEFORE NOT_AFTER OUT.xml

Roles and what each may write and read (deny by default):
  master   writes master/joint_state, status (partition = its name); reads operator/command,
           master/force
  mapper   writes slave/cartesian_command, master/force, status (its name); reads
           master/joint_state, slave/joint_state, slave/wrench, operator/command, status (every
           partition)
  slave    writes slave/joint_state, slave/wrench, status (its name); reads
           slave/cartesian_command, operator/command
  console  writes operator/command; reads status (every partition)
  observer writes nothing; reads every topic (status: every partition): the recorder, the probes
  viewer   writes nothing; reads master/joint_state, slave/joint_state, slave/cartesian_command
           (the commanded target it draws), slave/wrench and master/force (the forces it draws),
           status (every partition): teleop-view, live

Purpose (transport.security.purpose): production (the default) grants only the deployment's own
domain (transport.domain_id); development grants the `domains` range, for test and benchmark
PKIs whose runs move to private domains. make_pki.sh refuses a wider grant in production.
"""
import os
import sys
from xml.sax.saxutils import escape

_ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
sys.path.insert(0, os.path.join(_ROOT, "deploy"))
sys.path.insert(0, os.path.join(_ROOT, "tools", "report"))
import deployment_file  # noqa: E402  (deploy/deployment_file.py: files built on a base)
from recording_report.parameters import declaration, declared_bound  # noqa: E402  (config/parameters.json)

MASTER_JS = "master/joint_state"
CART_CMD = "slave/cartesian_command"
SLAVE_JS = "slave/joint_state"
OPERATOR = "operator/command"
STATUS = "status"
SLAVE_WRENCH = "slave/wrench"
MASTER_FORCE = "master/force"

# role -> (topics written, topics read); STATUS is always partitioned (see publish_blocks).
ROLES = {
    "master": ([MASTER_JS, STATUS], [OPERATOR, MASTER_FORCE]),
    "mapper": ([CART_CMD, MASTER_FORCE, STATUS], [MASTER_JS, SLAVE_JS, SLAVE_WRENCH, OPERATOR, STATUS]),
    "slave": ([SLAVE_JS, SLAVE_WRENCH, STATUS], [CART_CMD, OPERATOR]),
    "console": ([OPERATOR], [STATUS]),
    "observer": ([], [MASTER_JS, CART_CMD, SLAVE_JS, SLAVE_WRENCH, MASTER_FORCE, OPERATOR, STATUS]),
    "viewer": ([], [MASTER_JS, SLAVE_JS, CART_CMD, SLAVE_WRENCH, MASTER_FORCE, STATUS]),
}
# The keys' declarations (config/parameters.json, teleop-params --json): choices, defaults, bounds.
_SECURITY = ("deployment", "transport.security")
PURPOSES = tuple(declaration(*_SECURITY, "purpose")["choices"])  # production, development
DEFAULT_PURPOSE = declaration(*_SECURITY, "purpose")["default"]  # production
# protection word -> the governance's protection kind (encrypt: ENCRYPT, sign: SIGN)
PROTECTION = {p: p.upper() for p in declaration(*_SECURITY, "protection")["choices"]}
DEFAULT_TOPIC_PREFIX = declaration("deployment", "transport", "topic_prefix")["default"]  # teleop
# Every granted domain is a transport.domain_id (0..232).
DOMAIN_MIN = int(declared_bound("deployment", "transport", "domain_id", "min"))
DOMAIN_MAX = int(declared_bound("deployment", "transport", "domain_id", "max"))
# The PKI's file names, relative to pki_dir ({name}: the identity), as the stations default them.
FILE_KEYS = ("identity_ca", "permissions_ca", "identity_crl", "governance", "certificate", "private_key",
             "permissions")
FILE_DEFAULTS = {k: declaration(*_SECURITY, k)["default"] for k in FILE_KEYS}
NAME_CHARS = set("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789_-")


def fail(path, message):
    sys.exit(f"make_pki: {path}: {message}")


def load(path):
    try:
        root = deployment_file.load(path)
    except deployment_file.DeploymentError as e:
        fail(path, f"cannot read the deployment: {e}")
    transport = (root or {}).get("transport") if isinstance(root, dict) else None
    if not isinstance(transport, dict):
        fail(path, "no 'transport' section")
    security = transport.get("security")
    if security == "open":
        fail(path, "transport.security is 'open': this deployment runs without DDS Security, "
                   "there is nothing to make")
    if not isinstance(security, dict):
        fail(path, "transport.security: expected a map (see docs/security.md)")
    protection = security.get("protection")
    if protection not in PROTECTION:
        fail(path, f"transport.security.protection: '{protection}', expected {' or '.join(PROTECTION)}")
    domain_id = transport.get("domain_id")
    domains = security.get("domains", [domain_id, domain_id])
    if (not isinstance(domains, list) or len(domains) != 2
            or not all(isinstance(d, int) and DOMAIN_MIN <= d <= DOMAIN_MAX for d in domains)
            or domains[0] > domains[1]):
        fail(path, f"transport.security.domains: {domains}, expected [first, last] in {DOMAIN_MIN}..{DOMAIN_MAX}")
    purpose = security.get("purpose", DEFAULT_PURPOSE)
    if purpose not in PURPOSES:
        fail(path, f"transport.security.purpose: '{purpose}', expected {' or '.join(PURPOSES)}")
    # A production PKI grants its own domain and nothing else: a key stolen from one system must
    # not open another system's domain on the same network.
    if purpose == "production" and domains != [domain_id, domain_id]:
        fail(path, f"transport.security.domains: {domains} grants more than this deployment's domain "
                   f"{domain_id}; a production deployment grants only its own domain (say "
                   f"transport.security.purpose: development for a test or benchmark PKI)")
    identities = security.get("identities")
    if not isinstance(identities, dict) or not identities:
        fail(path, "transport.security.identities: expected a map of station name: role")
    for name, role in identities.items():
        if not isinstance(name, str) or not name or not set(name) <= NAME_CHARS or len(name) > 32:
            fail(path, f"transport.security.identities: bad name '{name}' (letters, digits, _ -)")
        if role not in ROLES:
            fail(path, f"transport.security.identities.{name}: role '{role}', expected one of "
                       + ", ".join(ROLES))
    try:
        pki_dir = deployment_file.resolve(path, ("transport", "security", "pki_dir"))
    except deployment_file.DeploymentError:
        pki_dir = None
    return {
        "pki_dir": pki_dir or "",
        "purpose": purpose,
        "prefix": transport.get("topic_prefix", DEFAULT_TOPIC_PREFIX),
        "protection": protection,
        "domains": domains,
        "identities": identities,
        "files": {k: security.get(k, d) for k, d in FILE_DEFAULTS.items()},
    }


def domains_xml(domains, indent):
    pad = " " * indent
    return (f"{pad}<domains>\n{pad}  <id_range><min>{domains[0]}</min><max>{domains[1]}</max>"
            f"</id_range>\n{pad}</domains>\n")


def governance(d):
    kind = PROTECTION[d["protection"]]
    # RTPS-message protection stays NONE: every submessage (data and discovery) is already
    # protected per endpoint, and protecting whole messages on top doubles the crypto work.
    # sign: the submessage MAC (metadata protection) covers the whole DATA submessage, payload
    # included; a payload MAC on top (data_protection_kind SIGN) is not decoded by Fast DDS 2.9.1
    # on the reliable topics ("Error decoding encoded payload", Status and operator commands
    # never arrive; measured, docs/security.md), so sign protects the payload through the
    # submessage only.
    return f"""<?xml version="1.0" encoding="UTF-8"?>
<dds xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance"
     xsi:noNamespaceSchemaLocation="http://www.omg.org/spec/DDS-SECURITY/20170901/omg_shared_ca_governance.xsd">
  <domain_access_rules>
    <domain_rule>
{domains_xml(d["domains"], 6)}      <allow_unauthenticated_participants>false</allow_unauthenticated_participants>
      <enable_join_access_control>true</enable_join_access_control>
      <discovery_protection_kind>{kind}</discovery_protection_kind>
      <liveliness_protection_kind>{kind}</liveliness_protection_kind>
      <rtps_protection_kind>NONE</rtps_protection_kind>
      <topic_access_rules>
        <topic_rule>
          <topic_expression>*</topic_expression>
          <enable_discovery_protection>true</enable_discovery_protection>
          <enable_liveliness_protection>true</enable_liveliness_protection>
          <enable_read_access_control>true</enable_read_access_control>
          <enable_write_access_control>true</enable_write_access_control>
          <metadata_protection_kind>{kind}</metadata_protection_kind>
          <data_protection_kind>{"NONE" if kind == "SIGN" else kind}</data_protection_kind>
        </topic_rule>
      </topic_access_rules>
    </domain_rule>
  </domain_access_rules>
</dds>
"""


def criteria(tag, prefix, topics, status_partition):
    """<publish>/<subscribe> blocks: one for the unpartitioned topics, one for status."""
    out = ""
    plain = [t for t in topics if t != STATUS]
    if plain:
        names = "".join(f"<topic>{escape(prefix)}/{t}</topic>" for t in plain)
        out += f"        <{tag}><topics>{names}</topics></{tag}>\n"
    if STATUS in topics:
        out += (f"        <{tag}><topics><topic>{escape(prefix)}/{STATUS}</topic></topics>"
                f"<partitions><partition>{escape(status_partition)}</partition></partitions>"
                f"</{tag}>\n")
    return out


def permissions(d, name, subject, not_before, not_after):
    role = d["identities"][name]
    writes, reads = ROLES[role]
    # A station writes its Status only in the partition of its own name; readers of Status
    # subscribe to every partition ('*').
    rules = criteria("publish", d["prefix"], writes, name) + \
        criteria("subscribe", d["prefix"], reads, "*")
    return f"""<?xml version="1.0" encoding="UTF-8"?>
<dds xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance"
     xsi:noNamespaceSchemaLocation="http://www.omg.org/spec/DDS-SECURITY/20170901/omg_shared_ca_permissions.xsd">
  <permissions>
    <grant name="{escape(name)}_{role}">
      <subject_name>{escape(subject)}</subject_name>
      <validity>
        <not_before>{not_before}</not_before>
        <not_after>{not_after}</not_after>
      </validity>
      <allow_rule>
{domains_xml(d["domains"], 8)}{rules}      </allow_rule>
      <default>DENY</default>
    </grant>
  </permissions>
</dds>
"""


def main(argv):
    if len(argv) < 3:
        sys.exit(__doc__)
    command, path = argv[1], argv[2]
    d = load(path)
    if command == "plan":
        print("protection", d["protection"])
        print("domains", d["domains"][0], d["domains"][1])
        print("prefix", d["prefix"])
        print("purpose", d["purpose"])
        if d["pki_dir"]:
            print("pki_dir", d["pki_dir"])
        for key, value in d["files"].items():
            print("file", key, value)
        for name, role in d["identities"].items():
            print("identity", name, role)
    elif command == "governance" and len(argv) == 4:
        with open(argv[3], "w", encoding="utf-8") as f:
            f.write(governance(d))
    elif command == "permissions" and len(argv) == 8:
        name = argv[3]
        if name not in d["identities"]:
            fail(path, f"no identity '{name}' in transport.security.identities")
        with open(argv[7], "w", encoding="utf-8") as f:
            f.write(permissions(d, name, argv[4], argv[5], argv[6]))
    else:
        sys.exit(__doc__)


if __name__ == "__main__":
    main(sys.argv)
