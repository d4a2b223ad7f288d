<?xml version="1.0"?>
<robot name="r" xmlns:xacro="http://www.ros.org/wiki/xacro">
  <xacro:property name="r" value="0.1"/>
  <link name="w"><visual><geometry>
    <cylinder radius="${r * }" length="0.05"/>
  </geometry></visual></link>
</robot>
