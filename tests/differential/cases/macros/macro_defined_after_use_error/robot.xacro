<?xml version="1.0"?>
<robot name="r" xmlns:xacro="http://www.ros.org/wiki/xacro">
  <xacro:m/>
  <xacro:macro name="m"><one/></xacro:macro>
</robot>
