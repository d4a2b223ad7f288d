<?xml version="1.0"?>
<robot name="r" xmlns:xacro="http://www.ros.org/wiki/xacro">
  <xacro:property name="a" value="${b * 2}"/>
  <xacro:property name="b" value="3"/>
  <x v="${a}"/>
</robot>
