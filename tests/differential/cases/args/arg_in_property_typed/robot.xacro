<?xml version="1.0"?>
<robot name="r" xmlns:xacro="http://www.ros.org/wiki/xacro">
  <xacro:arg name="n" default="4"/>
  <xacro:property name="p" value="$(arg n)"/>
  <x v="${p + 1}"/>
</robot>
