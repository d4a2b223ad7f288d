<?xml version="1.0"?>
<robot name="r" xmlns:xacro="http://www.ros.org/wiki/xacro">
  <xacro:macro name="m" params="x:=${undefined_name}">
    <a x="${x}"/>
  </xacro:macro>
  <xacro:m x="1"/>
</robot>
