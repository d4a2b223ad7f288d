<?xml version="1.0"?>
<robot name="r" xmlns:xacro="http://www.ros.org/wiki/xacro">
  <xacro:arg name="n" default="4"/>
  <x v="${int(xacro.arg('n')) + 1}" w="${$(arg n) + 1}" y="${xacro.arg('n') * 2}"/>
</robot>
