<?xml version="1.0"?>
<robot name="r" xmlns:xacro="http://www.ros.org/wiki/xacro">
  <xacro:include filename="inc.xacro" ns="lib"/>
  <xacro:lib.m/>
  <y v="${lib.p}"/>
</robot>
