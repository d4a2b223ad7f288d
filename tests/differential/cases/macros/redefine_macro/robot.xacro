<?xml version="1.0"?>
<robot name="r" xmlns:xacro="http://www.ros.org/wiki/xacro">
  <xacro:macro name="m"><one/></xacro:macro>
  <xacro:m/>
  <xacro:macro name="m"><two/></xacro:macro>
  <xacro:m/>
</robot>
