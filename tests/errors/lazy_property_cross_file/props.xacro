<?xml version="1.0"?>
<robot name="props" xmlns:xacro="http://www.ros.org/wiki/xacro">
  <xacro:property name="body_mass" value="2.0"/>
  <xacro:property name="body_ixx" value="${body_mass * body_width**2 / 12}"/>
</robot>
