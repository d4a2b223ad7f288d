<?xml version="1.0"?>
<robot name="r" xmlns:xacro="http://www.ros.org/wiki/xacro">
  <xacro:arg name="f" default="true"/>
  <x v="$(eval not f)"/>
</robot>
