<?xml version="1.0"?>
<robot name="r" xmlns:xacro="http://www.ros.org/wiki/xacro">
  <!-- arg doc -->
  <xacro:arg name="a" default="1"/>
  <x/>
</robot>
