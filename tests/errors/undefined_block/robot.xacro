<?xml version="1.0"?>
<robot name="r" xmlns:xacro="http://www.ros.org/wiki/xacro">
  <xacro:macro name="shape" params="*geometry">
    <visual>
      <xacro:insert_block name="geometri"/>
    </visual>
  </xacro:macro>
  <link name="l">
    <xacro:shape><box size="1 1 1"/></xacro:shape>
  </link>
</robot>
