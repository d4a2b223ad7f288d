<?xml version="1.0"?>
<robot name="r" xmlns:xacro="http://www.ros.org/wiki/xacro">
  <xacro:arg name="a" default="1"/>
  <xacro:arg name="b" default="2"/>
  <x v="$(arg a)-$(arg b)"/>
</robot>
