<?xml version="1.0"?>
<robot name="r" xmlns:xacro="http://www.ros.org/wiki/xacro">
  <xacro:property name="v" value="caller"/>
  <xacro:macro name="m" params="*b v">
    <xacro:insert_block name="b"/>
  </xacro:macro>
  <xacro:m v="param"><blk v="${v}"/></xacro:m>
</robot>
