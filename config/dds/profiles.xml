<?xml version="1.0" encoding="UTF-8" ?>
<!--
  Fast DDS participant profiles of the teleoperation system on one host, loaded explicitly by
  path (TransportConfig::profiles_file). The topics' writer and reader QoS, the same in every
  deployment, are in qos.xml next to this file (TransportConfig::qos_file).

  Participants:
    teleop_participant      default transports (shared memory on one host, UDPv4 otherwise).
    teleop_participant_udp  UDPv4 only, for tests across network namespaces and for any setup
                            where the traffic must really cross the network stack. Data-sharing
                            is a writer/reader QoS in Fast DDS 2.9, not a participant one, so the
                            transport layer switches it OFF on every writer and reader of a
                            participant without a shared-memory transport (Participant::
                            dataSharingAllowed()); otherwise data-sharing would still deliver
                            bounded types through /dev/shm between processes of one host.
-->
<dds xmlns="http://www.eprosima.com/XMLSchemas/fastRTPS_Profiles">
  <profiles>
    <transport_descriptors>
      <transport_descriptor>
        <transport_id>teleop_udpv4</transport_id>
        <type>UDPv4</type>
      </transport_descriptor>
    </transport_descriptors>

    <participant profile_name="teleop_participant">
      <rtps>
        <name>teleop</name>
        <builtin>
          <discovery_config>
            <!-- A participant that joins late (a restarted station) is found by the others' periodic
                 announcements if its own initial ones are missed: 1 s instead of Fast DDS's 3 s
                 bounds that wait. ASSUMPTION: 1 s; the lease stays at 20 s. -->
            <leaseAnnouncement>
              <sec>1</sec>
            </leaseAnnouncement>
          </discovery_config>
        </builtin>
      </rtps>
    </participant>

    <participant profile_name="teleop_participant_udp">
      <rtps>
        <name>teleop_udp</name>
        <builtin>
          <discovery_config>
            <!-- A participant that joins late (a restarted station) is found by the others' periodic
                 announcements if its own initial ones are missed: 1 s instead of Fast DDS's 3 s
                 bounds that wait. ASSUMPTION: 1 s; the lease stays at 20 s. -->
            <leaseAnnouncement>
              <sec>1</sec>
            </leaseAnnouncement>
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
