<?xml version="1.0"?>
<robot name="r" xmlns:xacro="http://www.ros.org/wiki/xacro">
  <xacro:property name="a" value="${b}"/>
  <xacro:property name="b" value="${a}"/>
  <x v="${a}"/>
</robot>
