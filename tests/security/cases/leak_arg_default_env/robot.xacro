<?xml version="1.0"?>
<robot xmlns:xacro="http://www.ros.org/wiki/xacro" name="r">
  <xacro:arg name="a" default="$(env @SECRET_ENV@)"/>
  <link name="$(arg a)"/>
</robot>
