<?xml version="1.0" encoding="UTF-8" ?>
<!--
  Fast DDS profiles for stations on separate hosts with a Discovery Server: UDPv4 only; every
  participant is a CLIENT of one server, so discovery needs neither multicast nor a peers list
  on the station hosts. Start the server on the console host (or any host all stations reach):

      fastdds discovery -i 0 -l 10.200.0.3 -p 11811

  (server id 0 has the GUID prefix 44.53.00.5f.45.50.52.4f.53.49.4d.41). This file names the
  server of the network-namespace test bed, 10.200.0.3:11811; for real hosts change the address
  (docs/deployment.md). The `fastdds` command is a Python wrapper: SIGINT to it does not stop the
  server child, stop the child by its pid.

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
        <name>teleop_udp_ds_client</name>
        <builtin>
          <discovery_config>
            <discoveryProtocol>CLIENT</discoveryProtocol>
            <discoveryServersList>
              <RemoteServer prefix="44.53.00.5f.45.50.52.4f.53.49.4d.41">
                <metatrafficUnicastLocatorList>
                  <locator><udpv4><address>10.200.0.3</address><port>11811</port></udpv4></locator>
                </metatrafficUnicastLocatorList>
              </RemoteServer>
            </discoveryServersList>
          </discovery_config>
        </builtin>
        <userTransports>
          <transport_id>teleop_udpv4</transport_id>
        </userTransports>
        <useBuiltinTransports>false</useBuiltinTransports>
      </rtps>
    </participant>
  </profiles>
</dds>
