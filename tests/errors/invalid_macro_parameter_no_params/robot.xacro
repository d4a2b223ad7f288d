<?xml version="1.0"?>
<robot name="r" xmlns:xacro="http://www.ros.org/wiki/xacro">
  <xacro:macro name="base">
    <link name="base_link"/>
  </xacro:macro>
  <xacro:base prefix="left_"/>
</robot>
