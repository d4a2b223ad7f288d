<?xml version="1.0"?>
<robot name="r" xmlns:xacro="http://www.ros.org/wiki/xacro">
  <xacro:macro name="m"><xacro:include filename="inc.xacro"/></xacro:macro>
  <xacro:m/>
  <xacro:m/>
</robot>
