<?xml version="1.0"?>
<robot name="r" xmlns:xacro="http://www.ros.org/wiki/xacro">
  <xacro:macro name="inner" params="*content">
    <link name="inner">
      <xacro:insert_block name="content"/>
    </link>
  </xacro:macro>
  <xacro:macro name="outer" params="*content">
    <xacro:inner>
      <xacro:insert_block name="content"/>
    </xacro:inner>
  </xacro:macro>
  <xacro:outer>
    <visual><geometry><sphere radius="${ball_radius}"/></geometry></visual>
  </xacro:outer>
</robot>
