<?xml version="1.0"?>
<robot name="r" xmlns:xacro="http://www.ros.org/wiki/xacro">
  <xacro:property name="b"><c v="${v}"/></xacro:property>
  <xacro:property name="v" value="1"/>
  <xacro:insert_block name="b"/>
  <xacro:property name="v" value="2"/>
  <xacro:insert_block name="b"/>
</robot>
