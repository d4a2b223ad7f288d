<?xml version="1.0"?>
<robot name="r" xmlns:xacro="http://www.ros.org/wiki/xacro">
  <xacro:property name="d" value="g"/>
  <xacro:macro name="m">
    <xacro:property name="d" default="local"/>
    <a v="${d}"/>
  </xacro:macro>
  <xacro:m/>
</robot>
