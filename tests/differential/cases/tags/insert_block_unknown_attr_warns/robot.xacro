<?xml version="1.0"?>
<robot name="r" xmlns:xacro="http://www.ros.org/wiki/xacro">
  <xacro:property name="b"><c/></xacro:property>
  <xacro:insert_block name="b" extra="1"/>
</robot>
