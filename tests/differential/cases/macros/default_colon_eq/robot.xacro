<?xml version="1.0"?>
<robot name="r" xmlns:xacro="http://www.ros.org/wiki/xacro">
  <xacro:macro name="m" params="a:=5">
    <x a="${a}"/>
  </xacro:macro>
  <xacro:m/>
  <xacro:m a="6"/>
</robot>
