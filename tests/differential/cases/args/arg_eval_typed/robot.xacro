<?xml version="1.0"?>
<robot name="r" xmlns:xacro="http://www.ros.org/wiki/xacro">
  <xacro:arg name="f" default="1.5"/>
  <x v="${xacro.arg('f') + 'x'}" w="$(eval f * 2)"/>
</robot>
