<?xml version="1.0"?>
<robot name="r" xmlns:xacro="http://www.ros.org/wiki/xacro">
  <xacro:property name="n" value="lib"/>
  <xacro:include filename="inc.xacro" ns="${n}2"/>
  <y v="${lib2.p}"/>
</robot>
