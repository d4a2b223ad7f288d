<?xml version="1.0"?>
<robot name="r" xmlns:xacro="http://www.ros.org/wiki/xacro">
  <xacro:property name="a" value="100"/>
  <xacro:macro name="m" params="a b:=${a * 2}">
    <x a="${a}" b="${b}"/>
  </xacro:macro>
  <xacro:m a="1"/>
</robot>
