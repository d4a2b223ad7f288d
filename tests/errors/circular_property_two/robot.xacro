<?xml version="1.0"?>
<robot name="r" xmlns:xacro="http://www.ros.org/wiki/xacro">
  <xacro:property name="a" value="${b + 1}"/>
  <xacro:property name="b" value="${a * 2}"/>
  <link name="l"><inertial><mass value="${a}"/></inertial></link>
</robot>
