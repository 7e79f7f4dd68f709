<?xml version="1.0" encoding="UTF-8" ?>
<!--
  Fast DDS profiles for stations on separate hosts without multicast: UDPv4 only, SIMPLE
  discovery sent by unicast to an initial peers list. This file lists the addresses of the
  network-namespace test bed (deploy/netns/run.sh): master host 10.200.0.1, slave host 10.200.0.2,
  console host 10.200.0.3. For real hosts use deploy/hosts/*/unicast_peers.xml with their
  addresses (docs/deployment.md).

  An initial peer without a port is tried on the well-known metatraffic unicast ports of
  participant ids 0..maxInitialPeersRange of the domain (7410 + 250 * domain + 2 * id). Several
  participants on one host (the master station and the mapper, plus teleopctl) take ids 0, 1, 2...
  ASSUMPTION: at most 4 DDS participants per host (maxInitialPeersRange 4).

  Multicast is off: the metatraffic unicast locator list names the host's own address (its port
  is left to Fast DDS, the well-known port of the participant id), which stops Fast DDS from
  creating the default multicast discovery locator.

  Participant: teleop_participant_udp (the same name as in profiles.xml). The topics' QoS
  are qos.xml's, next to this file.
-->
<dds xmlns="http://www.eprosima.com/XMLSchemas/fastRTPS_Profiles">
  <profiles>
    <transport_descriptors>
      <transport_descriptor>
        <transport_id>teleop_udpv4</transport_id>
        <type>UDPv4</type>
      </transport_descriptor>
    </transport_descriptors>

    <participant profile_name="teleop_participant_udp">
      <rtps>
        <name>teleop_udp_unicast</name>
        <builtin>
          <initialPeersList>
            <locator><udpv4><address>10.200.0.1</address></udpv4></locator>
            <locator><udpv4><address>10.200.0.2</address></udpv4></locator>
            <locator><udpv4><address>10.200.0.3</address></udpv4></locator>
          </initialPeersList>
          <metatrafficUnicastLocatorList>
            <locator><udpv4><address>0.0.0.0</address></udpv4></locator>
          </metatrafficUnicastLocatorList>
        </builtin>
        <userTransports>
          <transport_id>teleop_udpv4</transport_id>
        </userTransports>
        <useBuiltinTransports>false</useBuiltinTransports>
      </rtps>
    </participant>
  </profiles>
</dds>
