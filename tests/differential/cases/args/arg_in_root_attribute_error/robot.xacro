<?xml version="1.0"?>
<robot name="$(arg n)" xmlns:xacro="http://www.ros.org/wiki/xacro">
  <xacro:arg name="n" default="bot"/>
</robot>
