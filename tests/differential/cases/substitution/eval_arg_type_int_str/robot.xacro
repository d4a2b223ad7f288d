<?xml version="1.0"?>
<robot name="r" xmlns:xacro="http://www.ros.org/wiki/xacro">
  <xacro:arg name="i" default="007"/>
  <xacro:arg name="f" default="1.0"/>
  <x v="$(eval i + 1)" w="$(eval f)"/>
</robot>
