<?xml version="1.0"?>
<robot name="r" xmlns:xacro="http://www.ros.org/wiki/xacro">
  <xacro:include filename="outer.xacro" ns="a"/>
  <xacro:a.b.m/>
  <y v="${a.b.p}"/>
</robot>
