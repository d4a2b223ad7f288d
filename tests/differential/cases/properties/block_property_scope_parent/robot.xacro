<?xml version="1.0"?>
<robot name="r" xmlns:xacro="http://www.ros.org/wiki/xacro">
  <xacro:macro name="m">
    <xacro:property name="blk" scope="parent"><made_in_macro/></xacro:property>
  </xacro:macro>
  <xacro:m/>
  <xacro:insert_block name="blk"/>
</robot>
