<?xml version="1.0"?>
<robot name="r" xmlns:xacro="http://www.ros.org/wiki/xacro">
  <xacro:property name="b">
    <origin xyz="0 0 0"/>
    <geometry/>
  </xacro:property>
  <link name="l">
    <xacro:insert_block name="b"/>
  </link>
</robot>
