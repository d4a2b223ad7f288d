<?xml version="1.0"?>
<robot name="r" xmlns:xacro="http://www.ros.org/wiki/xacro">
  <xacro:macro name="c" params="v:=^"><x v="${v}"/></xacro:macro>
  <xacro:macro name="b" params="v:=^"><xacro:c/></xacro:macro>
  <xacro:property name="v" value="top"/>
  <xacro:b/>
</robot>
