<?xml version="1.0" encoding="UTF-8" ?>
<!-- Not well-formed: the participant element is never closed. -->
<dds xmlns="http://www.eprosima.com/XMLSchemas/fastRTPS_Profiles">
  <profiles>
    <participant profile_name="malformed_participant">
      <rtps>
        <name>malformed</name>
      </rtps>
  </profiles>
</dds>
