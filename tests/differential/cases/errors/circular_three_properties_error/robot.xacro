<?xml version="1.0"?>
<robot name="r" xmlns:xacro="http://www.ros.org/wiki/xacro">
  <xacro:property name="a" value="${b}"/>
  <xacro:property name="b" value="${c}"/>
  <xacro:property name="c" value="${a}"/>
  <x v="${a}"/>
</robot>
