<?xml version="1.0"?>
<robot name="r" xmlns:xacro="http://www.ros.org/wiki/xacro">
  <xacro:property name="g" value="1"/>
  <xacro:macro name="m"><x g="${g}"/></xacro:macro>
  <xacro:m/>
  <xacro:property name="g" value="2"/>
  <xacro:m/>
</robot>
