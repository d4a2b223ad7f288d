<?xml version="1.0"?>
<robot name="r">
  <xacro:property name="w" value="0.2"/>
  <link name="base"/>
</robot>
