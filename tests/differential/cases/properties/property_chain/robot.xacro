<?xml version="1.0"?>
<robot name="r" xmlns:xacro="http://www.ros.org/wiki/xacro">
  <xacro:property name="a" value="${b + 1}"/>
  <xacro:property name="b" value="${c + 1}"/>
  <xacro:property name="c" value="1"/>
  <x v="${a}"/>
</robot>
