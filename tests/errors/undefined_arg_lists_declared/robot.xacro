<?xml version="1.0"?>
<robot name="r" xmlns:xacro="http://www.ros.org/wiki/xacro">
  <xacro:arg name="prefix" default=""/>
  <xacro:arg name="use_gpu" default="false"/>
  <link name="$(arg prefix)base"/>
  <link name="$(arg robot_namespace)sensor"/>
</robot>
