<?xml version="1.0"?>
<robot name="r" xmlns:xacro="http://www.ros.org/wiki/xacro">
  <xacro:macro name="red"><c v="red"/></xacro:macro>
  <xacro:macro name="blue" params="s"><c v="blue ${s}"/></xacro:macro>
  <xacro:property name="which" value="blue"/>
  <xacro:call macro="${which}" s="1"/>
  <xacro:call macro="red"/>
</robot>
