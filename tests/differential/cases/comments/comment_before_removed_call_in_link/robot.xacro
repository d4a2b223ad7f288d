<?xml version="1.0"?>
<robot name="r" xmlns:xacro="http://www.ros.org/wiki/xacro">
  <xacro:macro name="m"><v/></xacro:macro>
  <link name="l">
    <!-- doc -->
    <xacro:m/>
    <other/>
  </link>
</robot>
