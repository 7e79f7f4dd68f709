<?xml version="1.0" encoding="UTF-8" ?>
<!--
  A variant measured by the restart benchmark (bench/restart, docs/restart_recovery.md):
  config/dds/profiles.xml's teleop_participant (shared memory and UDPv4, restart-safe participant
  ids) with data-sharing off on every writer and reader (property teleop.data_sharing), so that
  samples between processes take the shared-memory transport's ports instead of data-sharing.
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
              <name>teleop.data_sharing</name>
              <value>off</value>
            </property>
          </properties>
        </propertiesPolicy>
      </rtps>
    </participant>
  </profiles>
</dds>
