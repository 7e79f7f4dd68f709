#!/usr/bin/python3
"""Checks the DDS profile files and the deployment files against the files they name.

    dds_profiles_test.py SOURCE_DIR

- The topics' QoS (data_writer, data_reader profiles) are in config/dds/qos.xml only, six of
  them, and nowhere else: every participant profiles file of config/dds/ and deploy/hosts/ holds
  participants and transports only, so a QoS change is made once.
- Its teleop_participant_udp uses UDPv4 only (no builtin transports, so no shared memory).
- unicast: initial peers and no multicast metatraffic locator; discovery server: CLIENT of a
  server locator with a port.
- Every deployment file of config/deployments/ (netns_*, two_host_*, three_host_*) and
  deploy/hosts/ names files that exist, and a participant profile that its profiles file defines.
"""
import glob
import os
import sys
import xml.etree.ElementTree as ET

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "deploy"))
import deployment_file  # noqa: E402  (deploy/deployment_file.py: files built on a base)

NS = {"d": "http://www.eprosima.com/XMLSchemas/fastRTPS_Profiles"}
failures = []


def check(ok, text):
    print(("PASS " if ok else "FAIL ") + text)
    if not ok:
        failures.append(text)


def canonical(element):
    return ET.canonicalize(ET.tostring(element, encoding="unicode"), strip_text=True)


def endpoints(root):
    profiles = root.find("d:profiles", NS)
    return {(e.tag, e.get("profile_name")): canonical(e)
            for e in profiles if e.tag.endswith("data_writer") or e.tag.endswith("data_reader")}


def main(source):
    qos_root = ET.parse(os.path.join(source, "config/dds/qos.xml")).getroot()
    check(len(endpoints(qos_root)) == 6, "qos.xml has 6 endpoint profiles")
    check(qos_root.find("d:profiles/d:participant", NS) is None, "qos.xml defines no participant")
    for path in sorted(glob.glob(os.path.join(source, "config/dds/*.xml"))) + \
            sorted(glob.glob(os.path.join(source, "deploy/hosts/**/*.xml"), recursive=True)):
        if not path.endswith("/qos.xml"):
            check(not endpoints(ET.parse(path).getroot()),
                  "%s: no endpoint profiles (they are qos.xml's)" % os.path.relpath(path, source))
    files = [f for f in sorted(glob.glob(os.path.join(source, "config/dds/*.xml")))
             if not f.endswith("/profiles.xml") and not f.endswith("/qos.xml")]
    files += sorted(glob.glob(os.path.join(source, "deploy/hosts/**/*.xml"), recursive=True))
    check(len(files) >= 3, "%d deployment profile files" % len(files))
    for path in files:
        name = os.path.relpath(path, source)
        root = ET.parse(path).getroot()
        participant = root.find("d:profiles/d:participant[@profile_name='teleop_participant_udp']", NS)
        check(participant is not None, "%s: defines teleop_participant_udp" % name)
        if participant is None:
            continue
        rtps = participant.find("d:rtps", NS)
        check(rtps.findtext("d:useBuiltinTransports", namespaces=NS) == "false", "%s: builtin transports off" % name)
        ids = [t.text for t in rtps.findall("d:userTransports/d:transport_id", NS)]
        kinds = {d.findtext("d:transport_id", namespaces=NS): d.findtext("d:type", namespaces=NS)
                 for d in root.findall("d:profiles/d:transport_descriptors/d:transport_descriptor", NS)}
        check(ids and all(kinds.get(i) == "UDPv4" for i in ids), "%s: user transports %s are UDPv4" % (name, ids))
        builtin = rtps.find("d:builtin", NS)
        if "unicast" in os.path.basename(path):
            peers = builtin.findall("d:initialPeersList/d:locator/d:udpv4/d:address", NS) if builtin is not None else []
            check(len(peers) >= 2, "%s: %d initial peers" % (name, len(peers)))
            meta = builtin.findall("d:metatrafficUnicastLocatorList/d:locator", NS)
            multicast = builtin.findall("d:metatrafficMulticastLocatorList/d:locator", NS)
            check(len(meta) >= 1 and not multicast, "%s: unicast metatraffic locator, no multicast one" % name)
        if "discovery_server" in os.path.basename(path):
            protocol = builtin.findtext("d:discovery_config/d:discoveryProtocol", namespaces=NS)
            port = builtin.findtext(
                "d:discovery_config/d:discoveryServersList/d:RemoteServer/d:metatrafficUnicastLocatorList/d:locator/d:udpv4/d:port",
                namespaces=NS)
            check(protocol == "CLIENT" and port is not None, "%s: CLIENT of a server at port %s" % (name, port))

    deployments = []
    for pattern in ("netns_*.yaml", "two_host_*.yaml", "three_host_*.yaml"):
        deployments += sorted(glob.glob(os.path.join(source, "config/deployments", pattern)))
    deployments += sorted(glob.glob(os.path.join(source, "deploy/hosts/**/*.yaml"), recursive=True))
    check(len(deployments) >= 2, "%d deployment files" % len(deployments))
    for path in deployments:
        name = os.path.relpath(path, source)
        host_dir = os.path.dirname(path)

        def installed(value):
            # Host files name an install location (/opt/teleop/...), the repository's tree below it,
            # and /etc/teleop/ the host's own folder of deploy/hosts.
            if value.startswith("/opt/teleop/"):
                return os.path.join(source, value[len("/opt/teleop/"):])
            if value.startswith("/etc/teleop/"):
                return os.path.join(host_dir, value[len("/etc/teleop/"):])
            return value

        def named(*keys):
            value = deployment_file.resolve(path, keys, installed)
            return installed(value) if value else value

        profiles_file = named("transport", "profiles_file")
        files = [profiles_file, named("robots", "master"), named("robots", "slave"),
                 named("master_station", "constraints"),
                 named("transport", "qos_file") or os.path.join(os.path.dirname(profiles_file), "qos.xml")]
        missing = [v for v in files if not v or not os.path.isfile(v)]
        check(not missing, "%s: named files exist %s" % (name, missing or ""))
        profile = deployment_file.lookup(path, ("transport", "participant_profile"), installed)[0] \
            or "teleop_participant"
        if os.path.isfile(profiles_file):
            root = ET.parse(profiles_file).getroot()
            found = root.find("d:profiles/d:participant[@profile_name='%s']" % profile, NS) is not None
            check(found, "%s: participant profile %s in %s" % (name, profile, os.path.basename(profiles_file)))
    print("%d check(s) failed" % len(failures) if failures else "all checks passed")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1]))
