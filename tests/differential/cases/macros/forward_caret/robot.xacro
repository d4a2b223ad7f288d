<?xml version="1.0"?>
<robot name="r" xmlns:xacro="http://www.ros.org/wiki/xacro">
  <xacro:property name="a" value="outer"/>
  <xacro:macro name="m" params="a:=^">
    <x a="${a}"/>
  </xacro:macro>
  <xacro:m/>
  <xacro:m a="given"/>
</robot>
