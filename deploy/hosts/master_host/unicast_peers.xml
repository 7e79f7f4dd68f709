<?xml version="1.0" encoding="UTF-8" ?>
<!--
  Fast DDS profiles of the master host (192.0.2.10) in a deployment without multicast:
  UDPv4 only, SIMPLE discovery by unicast to the initial peers (every host of the deployment),
  listening for discovery on this host's own address only. Replace the 192.0.2.x documentation
  addresses by the real ones: master host 192.0.2.10, slave host 192.0.2.20, console host
  192.0.2.30. Ports (domain 42): 17910 + 2 * participant id (discovery) and 17911 + 2 * id (data)
  for participant ids 0..3; docs/deployment.md.

  Participant: teleop_participant_udp. The topics' QoS are config/dds/qos.xml's (the
  deployment file's transport.qos_file names the installed copy).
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
        <name>teleop_master_host</name>
        <builtin>
          <initialPeersList>
            <locator><udpv4><address>192.0.2.10</address></udpv4></locator>
            <locator><udpv4><address>192.0.2.20</address></udpv4></locator>
            <locator><udpv4><address>192.0.2.30</address></udpv4></locator>
          </initialPeersList>
          <metatrafficUnicastLocatorList>
            <locator><udpv4><address>192.0.2.10</address></udpv4></locator>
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
