<?xml version="1.0"?>
<robot name="r" xmlns:xacro="http://www.ros.org/wiki/xacro">
  <!-- c1 -->

  <xacro:property name="a" value="1"/>
  <xacro:property name="b" value="1"/>
  <x/>
</robot>
