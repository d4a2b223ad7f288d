<?xml version="1.0"?>
<robot name="r" xmlns:xacro="http://www.ros.org/wiki/xacro">
  <xacro:arg name="gpu" default="false"/>
  <xacro:if value="$(arg gpu)"><gpu/></xacro:if>
  <xacro:unless value="$(arg gpu)"><cpu/></xacro:unless>
</robot>
