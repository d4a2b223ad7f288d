<?xml version="1.0"?>
<robot name="r" xmlns:xacro="http://www.ros.org/wiki/xacro">
  <xacro:if value="1"><xacro:macro name="yes"><y/></xacro:macro></xacro:if>
  <xacro:if value="0"><xacro:macro name="yes"><n/></xacro:macro></xacro:if>
  <xacro:yes/>
</robot>
