<?xml version="1.0" encoding="UTF-8" ?>
<!-- Well-formed XML that is not a Fast DDS profiles file at all. -->
<robot name="titan">
  <link name="base"/>
</robot>
