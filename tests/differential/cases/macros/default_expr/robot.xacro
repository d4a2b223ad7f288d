<?xml version="1.0"?>
<robot name="r" xmlns:xacro="http://www.ros.org/wiki/xacro">
  <xacro:property name="g" value="2"/>
  <xacro:macro name="m" params="a:=${g * 10 + 1} b">
    <x a="${a}" b="${b}"/>
  </xacro:macro>
  <xacro:m b="0"/>
</robot>
