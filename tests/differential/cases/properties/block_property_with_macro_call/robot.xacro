<?xml version="1.0"?>
<robot name="r" xmlns:xacro="http://www.ros.org/wiki/xacro">
  <xacro:macro name="m" params="v"><c v="${v}"/></xacro:macro>
  <xacro:property name="b"><xacro:m v="1"/></xacro:property>
  <xacro:insert_block name="b"/>
</robot>
