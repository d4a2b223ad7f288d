<?xml version="1.0"?>
<robot name="r" xmlns:xacro="http://www.ros.org/wiki/xacro">
  <xacro:macro name="m"><a v="${nope}"/></xacro:macro>
  <xacro:m/>
</robot>
