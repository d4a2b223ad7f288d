<?xml version="1.0"?>
<robot name="r" xmlns:xacro="http://www.ros.org/wiki/xacro">
  <xacro:macro name="m">
    <x/>
  </xacro:macro>
  <xacro:m>
    <xacro:property name="leaked" value="yes"/>
  </xacro:m>
  <y v="${leaked}"/>
</robot>
