<?xml version="1.0"?>
<robot name="r" xmlns:xacro="http://www.ros.org/wiki/xacro">
  <xacro:arg name="a" default="A"/>
  <xacro:arg name="b" default="$(arg a)_B"/>
  <x v="$(arg b)"/>
</robot>
