<?xml version="1.0"?>
<robot name="r" xmlns:xacro="http://www.ros.org/wiki/xacro">
  <xacro:macro name="m">
    <xacro:attribute name="lost" value="1"/>
    <x/>
  </xacro:macro>
  <link name="l"><xacro:m/></link>
</robot>
