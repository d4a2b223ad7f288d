<?xml version="1.0"?>
<robot name="r" xmlns:xacro="http://www.ros.org/wiki/xacro">
  <xacro:property name="d" value="2"/>
  <xacro:macro name="m" params="x:=${d}">
    <a x="${x}"/>
  </xacro:macro>
  <xacro:m x="1"/>
  <xacro:m/>
</robot>
