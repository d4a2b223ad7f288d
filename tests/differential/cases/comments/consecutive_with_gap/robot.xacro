<?xml version="1.0"?>
<robot name="r" xmlns:xacro="http://www.ros.org/wiki/xacro">
  <!-- kept -->

  <!-- removed 1 -->
  <!-- removed 2 -->
  <xacro:property name="p" value="1"/>
  <x/>
</robot>
