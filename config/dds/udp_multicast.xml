<?xml version="1.0" encoding="UTF-8" ?>
<!--
  Fast DDS profiles for stations on separate hosts: UDPv4 only, SIMPLE discovery over multicast
  (239.255.0.1, port 7400 + 250 * domain). Use where the hosts share one LAN segment (or a switch
  that forwards multicast). No shared memory: every sample crosses the network stack, and the
  transport layer switches data-sharing off for a participant without a shared-memory transport.

  Participant: teleop_participant_udp (the same name as in profiles.xml, so a deployment file only
  changes profiles_file). The topics' QoS are qos.xml's, next to this
  file.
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
        <name>teleop_udp_multicast</name>
        <userTransports>
          <transport_id>teleop_udpv4</transport_id>
        </userTransports>
        <useBuiltinTransports>false</useBuiltinTransports>
      </rtps>
    </participant>
  </profiles>
</dds>
