<?xml version="1.0"?>
<robot name="r" xmlns:xacro="http://www.ros.org/wiki/xacro">
  <xacro:macro name="m" params="b:=1 a:=">
    <x a="${a}"/>
  </xacro:macro>
  <xacro:m/>
</robot>
