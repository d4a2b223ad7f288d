<?xml version="1.0"?>
<robot name="r" xmlns:xacro="http://www.ros.org/wiki/xacro">
  <xacro:property name="nope" remove="true"><child/></xacro:property>
  <xacro:insert_block name="nope"/>
</robot>
