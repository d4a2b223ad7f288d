<?xml version="1.0"?>
<robot name="r" xmlns:xacro="http://www.ros.org/wiki/xacro">
  <xacro:macro name="a"><xacro:b/></xacro:macro>
  <xacro:macro name="b"><x v="${1/0}"/></xacro:macro>
  <xacro:a/>
</robot>
