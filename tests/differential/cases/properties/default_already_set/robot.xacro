<?xml version="1.0"?>
<robot name="r" xmlns:xacro="http://www.ros.org/wiki/xacro">
  <xacro:property name="d" value="1"/>
  <xacro:property name="d" default="5"/>
  <a v="${d}"/>
</robot>
