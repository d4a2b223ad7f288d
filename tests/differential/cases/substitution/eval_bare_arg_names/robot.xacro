<?xml version="1.0"?>
<robot name="r" xmlns:xacro="http://www.ros.org/wiki/xacro">
  <xacro:arg name="a" default="2"/>
  <xacro:arg name="b" default="0.5"/>
  <x v="$(eval a * b)" w="$(eval a + 1)"/>
</robot>
