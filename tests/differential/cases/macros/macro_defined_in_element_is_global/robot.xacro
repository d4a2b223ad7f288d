<?xml version="1.0"?>
<robot name="r" xmlns:xacro="http://www.ros.org/wiki/xacro">
  <link name="l">
    <xacro:macro name="m"><x/></xacro:macro>
  </link>
  <xacro:m/>
</robot>
