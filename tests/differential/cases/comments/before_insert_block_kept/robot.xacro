<?xml version="1.0"?>
<robot name="r" xmlns:xacro="http://www.ros.org/wiki/xacro">
  <xacro:property name="b"><blk/></xacro:property>
  <!-- kept before insert_block -->
  <xacro:insert_block name="b"/>
</robot>
