<?xml version="1.0"?>
<robot name="r" xmlns:xacro="http://www.ros.org/wiki/xacro">
  <xacro:property name="p" value="1"/>
  <xacro:property name="p" remove="${1 == 1}"/>
  <xacro:property name="p" default="2"/>
  <a v="${p}"/>
</robot>
