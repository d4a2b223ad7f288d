<?xml version="1.0"?>
<robot name="r" xmlns:xacro="http://www.ros.org/wiki/xacro">
  <xacro:macro name="m">
    <!-- body comment kept -->
    <a/>
    <!-- removed -->
    <xacro:property name="q" value="1"/>
  </xacro:macro>
  <xacro:m/>
</robot>
