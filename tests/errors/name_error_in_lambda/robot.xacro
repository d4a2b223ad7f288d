<?xml version="1.0"?>
<robot name="r" xmlns:xacro="http://www.ros.org/wiki/xacro">
  <xacro:property name="scale" value="${lambda v: v * factor}"/>
  <link name="l"><inertial><mass value="${scale(2)}"/></inertial></link>
</robot>
