<?xml version="1.0"?>
<robot name="r" xmlns:xacro="http://www.ros.org/wiki/xacro">
  <xacro:macro name="part" params="name *visual *collision">
    <link name="${name}">
      <xacro:insert_block name="visual"/>
      <xacro:insert_block name="collision"/>
    </link>
  </xacro:macro>
  <xacro:part name="p">
    <visual><geometry><box size="1 1 1"/></geometry></visual>
  </xacro:part>
</robot>
