<?xml version="1.0"?>
<robot name="r" xmlns:xacro="http://www.ros.org/wiki/xacro">
  <xacro:arg name="foo" default="bar"/>
  <xacro:property name="which" value="foo"/>
  <a v="$(arg ${which})"/>
</robot>
