<?xml version="1.0"?>
<robot name="r" xmlns:xacro="http://www.ros.org/wiki/xacro">
  <xacro:arg name="x" default="fromarg"/>
  <xacro:macro name="m" params="a:=$(arg x)">
    <x a="${a}"/>
  </xacro:macro>
  <xacro:m/>
</robot>
