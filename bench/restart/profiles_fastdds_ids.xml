<?xml version="1.0" encoding="UTF-8" ?>
<!--
  The benchmark's baseline (bench/restart, docs/restart_recovery.md): config/dds/profiles.xml's
  teleop_participant with Fast DDS 2.9's own choice of participant ids (every process starts at
  id 0, so a station restarted after a crash listens on its predecessor's shared-memory ports)
  instead of the transport layer's restart-safe ids. Not for deployments.
-->
<dds xmlns="http://www.eprosima.com/XMLSchemas/fastRTPS_Profiles">
  <profiles>
    <participant profile_name="teleop_participant">
      <rtps>
        <name>teleop</name>
        <builtin>
          <discovery_config>
            <leaseAnnouncement>
              <sec>0</sec>
              <nanosec>250000000</nanosec>
            </leaseAnnouncement>
          </discovery_config>
        </builtin>
        <propertiesPolicy>
          <properties>
            <property>
              <name>teleop.participant_id_choice</name>
              <value>fastdds</value>
            </property>
          </properties>
        </propertiesPolicy>
      </rtps>
    </participant>
  </profiles>
</dds>
