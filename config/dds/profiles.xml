<?xml version="1.0" encoding="UTF-8" ?>
<!--
  Fast DDS participant profiles of the teleoperation system on one host, loaded explicitly by
  path (TransportConfig::profiles_file). The topics' writer and reader QoS, the same in every
  deployment, are in qos.xml next to this file (TransportConfig::qos_file).

  Participants:
    teleop_participant_udp  UDPv4 only: the local deployments' profile (local.yaml), the tests
                            across network namespaces, and any setup where the traffic must really
                            cross the network stack. Data-sharing is a writer/reader QoS in Fast
                            DDS 2.9, not a participant one, so the transport layer switches it OFF
                            on every writer and reader of a participant without a shared-memory
                            transport (Participant::dataSharingAllowed()); otherwise data-sharing
                            would still deliver bounded types through /dev/shm between processes
                            of one host. A station killed with SIGKILL leaves nothing behind that
                            the others or its successor depend on (kernel sockets): a restarted
                            station was heard again and heard its inputs within 2 s in every one of
                            the restart benchmark's cycles (docs/restart_recovery.md).
    teleop_participant      Fast DDS's builtin transports (shared memory on one host, UDPv4
                            otherwise) with data-sharing. Fast DDS 2.9's shared memory does not
                            recover well from a killed process (docs/restart_recovery.md): the
                            transport layer gives such a participant a participant id whose
                            shared-memory ports no crashed process left (shm_ports.hpp), which
                            cuts a restart from 2-4 s to under 1 s, but restarts with data-sharing
                            still sometimes left a pair of stations unmatched. Not used by a
                            shipped deployment; kept for measurements (bench/restart).

  Properties of the transport layer (removed before Fast DDS sees them), in <propertiesPolicy>:
    teleop.participant_id_choice  restart_safe (default) | fastdds (Fast DDS 2.9's own ids, which
                                  reuse a killed process's shared-memory ports: for measuring)
    teleop.data_sharing           auto (default: on with a shared-memory transport) | off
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
            <!-- A participant that joins late (a restarted station) learns of the others from
                 their periodic announcements: every 0.25 s instead of Fast DDS's 3 s bounds that
                 wait (docs/restart_recovery.md: with 1 s, a restarted station was first heard
                 after up to 1.2 s; with 0.25 s after 0.05-0.25 s). ASSUMPTION: 0.25 s; the lease
                 stays at 20 s. -->
            <leaseAnnouncement>
              <sec>0</sec>
              <nanosec>250000000</nanosec>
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
            <!-- As teleop_participant: announcements every 0.25 s (ASSUMPTION), lease 20 s. -->
            <leaseAnnouncement>
              <sec>0</sec>
              <nanosec>250000000</nanosec>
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
