<?xml version="1.0"?>
<robot xmlns:xacro="http://www.ros.org/wiki/xacro" name="r">
  <xacro:macro name="m" params="p:=${python.vars(python.str)}"><a v="${p}"/></xacro:macro>
  <xacro:m/>
</robot>
