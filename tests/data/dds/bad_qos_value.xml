<?xml version="1.0" encoding="UTF-8" ?>
<!-- Well-formed XML with a reliability kind Fast DDS does not know. -->
<dds xmlns="http://www.eprosima.com/XMLSchemas/fastRTPS_Profiles">
  <profiles>
    <data_writer profile_name="bad_qos_value_writer">
      <qos>
        <reliability>
          <kind>SOMETIMES</kind>
        </reliability>
      </qos>
    </data_writer>
  </profiles>
</dds>
