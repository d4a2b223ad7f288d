<?xml version="1.0"?>
<robot name="r" xmlns:xacro="http://www.ros.org/wiki/xacro">
  <xacro:arg name="count" default="two"/>
  <link name="l_${int('$(arg count)') + 1}"/>
</robot>
