<?xml version="1.0"?>
<robot name="r" xmlns:xacro="http://www.ros.org/wiki/xacro">
  <xacro:macro name="m" params="a:=^|fallback b:=^|1">
    <x a="${a}" b="${b}"/>
  </xacro:macro>
  <xacro:property name="b" value="2"/>
  <xacro:m/>
</robot>
