<?xml version="1.0"?>
<robot name="r" xmlns:xacro="http://www.ros.org/wiki/xacro">
  <xacro:property name="x" value="caller"/>
  <xacro:macro name="m" params="*a">
    <xacro:property name="x" value="macro"/>
    <xacro:insert_block name="a"/>
  </xacro:macro>
  <xacro:m><blk v="$${x}" w="${x}"/></xacro:m>
</robot>
