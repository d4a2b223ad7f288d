<?xml version="1.0"?>
<robot name="r" xmlns:xacro="http://www.ros.org/wiki/xacro">
  <xacro:macro name="m" params="a := 5   b:= 6">
    <x a="${a}" b="${b}"/>
  </xacro:macro>
  <xacro:m/>
</robot>
