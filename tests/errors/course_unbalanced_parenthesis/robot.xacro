<?xml version="1.0"?>
<robot name="gurdy" xmlns:xacro="http://www.ros.org/wiki/xacro">
  <xacro:property name="m" value="0.02"/>
  <xacro:property name="r" value="0.02"/>
  <xacro:property name="h" value="0.01"/>
  <xacro:property name="head_ixx" value="${(m/12.0)*(3*r*r+h*h))}"/>
  <link name="head_link">
    <inertial>
      <mass value="${m}"/>
      <inertia ixx="${head_ixx}" ixy="0" ixz="0" iyy="${head_ixx}" iyz="0" izz="0.000004"/>
    </inertial>
  </link>
</robot>
