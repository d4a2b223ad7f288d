<?xml version="1.0"?>
<robot name="r" xmlns:xacro="http://www.ros.org/wiki/xacro">
  <xacro:arg name="n" default="5"/>
  <x v="${xacro.arg('n') + '1'}"/>
</robot>
