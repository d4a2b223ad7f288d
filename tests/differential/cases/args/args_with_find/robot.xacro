<?xml version="1.0"?>
<robot name="r" xmlns:xacro="http://www.ros.org/wiki/xacro">
  <xacro:arg name="model" default="$$(find mypkg)/m.stl"/>
  <x v="$(arg model)"/>
</robot>
