<?xml version="1.0"?>
<robot name="r" xmlns:xacro="http://www.ros.org/wiki/xacro">
  <xacro:property name="a" value="${1.0}"/>
  <xacro:property name="b" value="x${1.0}"/>
  <c v="${a * 2}" w="${b * 2}"/>
</robot>
