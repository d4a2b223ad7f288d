<?xml version="1.0"?>
<robot name="r" xmlns:xacro="http://www.ros.org/wiki/xacro">
  <xacro:arg name="a" default="3"/>
  <x v="$(eval arg('a') + 1)"/>
</robot>
