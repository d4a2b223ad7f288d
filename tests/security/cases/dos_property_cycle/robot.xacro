<?xml version="1.0"?>
<robot xmlns:xacro="http://www.ros.org/wiki/xacro" name="r">
  <xacro:property name="a" value="${b}"/>
  <xacro:property name="b" value="${a}"/>
  <link name="${a}"/>
</robot>
