<?xml version="1.0"?>
<robot name="r" xmlns:xacro="http://www.ros.org/wiki/xacro">
  <xacro:property name="p" value="2"/>
  <xacro:arg name="a" default="${p * 3}"/>
  <x v="$(arg a)"/>
</robot>
