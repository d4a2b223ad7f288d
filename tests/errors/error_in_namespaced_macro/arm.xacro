<?xml version="1.0"?>
<robot name="arm" xmlns:xacro="http://www.ros.org/wiki/xacro">
  <xacro:property name="segment_length" value="0.3"/>
  <xacro:macro name="segment" params="n">
    <link name="segment_${n}">
      <visual><geometry><cylinder radius="0.02" length="${segment_lenght}"/></geometry></visual>
    </link>
  </xacro:macro>
</robot>
