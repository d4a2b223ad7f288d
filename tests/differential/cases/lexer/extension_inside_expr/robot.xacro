<?xml version="1.0"?>
<robot name="r" xmlns:xacro="http://www.ros.org/wiki/xacro">
  <xacro:arg name="n" default="3"/>
  <a v="${$(arg n) * 2}"/>
</robot>
