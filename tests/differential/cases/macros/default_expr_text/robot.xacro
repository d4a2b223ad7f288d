<?xml version="1.0"?>
<robot name="r" xmlns:xacro="http://www.ros.org/wiki/xacro">
  <xacro:property name="g" value="2"/>
  <xacro:macro name="m" params="a:=pre_${g}_post">
    <x a="${a}"/>
  </xacro:macro>
  <xacro:m/>
</robot>
