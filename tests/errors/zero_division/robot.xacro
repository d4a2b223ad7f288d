<?xml version="1.0"?>
<robot name="r" xmlns:xacro="http://www.ros.org/wiki/xacro">
  <xacro:property name="count" value="0"/>
  <xacro:property name="mass" value="2.0"/>
  <link name="l"><inertial><mass value="${mass / count}"/></inertial></link>
</robot>
