<?xml version="1.0"?>
<robot name="r" xmlns:xacro="http://www.ros.org/wiki/xacro">
  <xacro:arg name="which" default="leg"/>
  <xacro:include filename="$(arg which).xacro"/>
</robot>
