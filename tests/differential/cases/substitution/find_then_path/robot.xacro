<?xml version="1.0"?>
<robot name="r" xmlns:xacro="http://www.ros.org/wiki/xacro">
  <xacro:arg name="f" default="m.stl"/>
  <x v="package://$(find mypkg)/$(arg f)"/>
</robot>
