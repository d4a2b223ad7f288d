<?xml version="1.0"?>
<robot name="r" xmlns:xacro="http://www.ros.org/wiki/xacro">
  <xacro:arg name="b" default="false"/>
  <xacro:if value="$(arg b)"><yes/></xacro:if>
</robot>
