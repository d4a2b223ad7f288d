<?xml version="1.0"?>
<robot name="r" xmlns:xacro="http://www.ros.org/wiki/xacro">
  <!-- macro doc -->
  <xacro:macro name="m"><y/></xacro:macro>
  <xacro:m/>
</robot>
