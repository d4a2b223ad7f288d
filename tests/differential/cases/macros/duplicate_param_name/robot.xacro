<?xml version="1.0"?>
<robot name="r" xmlns:xacro="http://www.ros.org/wiki/xacro">
  <xacro:macro name="m" params="a a:=2">
    <x a="${a}"/>
  </xacro:macro>
  <xacro:m a="1"/>
</robot>
