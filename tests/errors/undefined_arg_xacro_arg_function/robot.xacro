<?xml version="1.0"?>
<robot name="r" xmlns:xacro="http://www.ros.org/wiki/xacro">
  <xacro:arg name="wheel_radius" default="0.1"/>
  <xacro:property name="r" value="${float(xacro.arg('wheel_radius'))}"/>
  <xacro:property name="w" value="${float(xacro.arg('wheel_width'))}"/>
  <link name="l"><visual><geometry><cylinder radius="${r}" length="${w}"/></geometry></visual></link>
</robot>
