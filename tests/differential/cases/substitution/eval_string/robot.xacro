<?xml version="1.0"?>
<robot name="r" xmlns:xacro="http://www.ros.org/wiki/xacro">
  <xacro:arg name="s" default="abc"/>
  <x v="$(eval s + 'def')" w="$(eval s[::-1] * 2)"/>
</robot>
