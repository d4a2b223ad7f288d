<?xml version="1.0"?>
<robot name="r" xmlns:xacro="http://www.ros.org/wiki/xacro">
  <xacro:property name="p" value="$(arg a)"/>
  <xacro:arg name="a" default="late"/>
  <x v="${p}"/>
</robot>
