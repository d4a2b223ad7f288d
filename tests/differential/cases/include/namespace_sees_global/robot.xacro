<?xml version="1.0"?>
<robot name="r" xmlns:xacro="http://www.ros.org/wiki/xacro">
  <xacro:property name="g" value="global"/>
  <xacro:include filename="inc.xacro" ns="lib"/>
  <xacro:lib.m/>
</robot>
