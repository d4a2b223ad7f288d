<?xml version="1.0"?>
<robot name="r" xmlns:xacro="http://www.ros.org/wiki/xacro">
  <xacro:arg name="a" default="7"/>
  <xacro:property name="p" value="$(arg a)"/>
  <x v="${p * 2}"/>
</robot>
