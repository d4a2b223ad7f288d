<?xml version="1.0"?>
<robot name="r" xmlns:xacro="http://www.ros.org/wiki/xacro">
  <xacro:macro name="part" params="name *visual">
    <link name="${name}">
      <xacro:insert_block name="visual"/>
    </link>
  </xacro:macro>
  <xacro:part name="p">
    <visual><geometry><box size="1 1 1"/></geometry></visual>
    <collision><geometry><box size="1 1 1"/></geometry></collision>
  </xacro:part>
</robot>
