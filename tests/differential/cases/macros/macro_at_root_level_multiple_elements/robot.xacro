<?xml version="1.0"?>
<robot name="r" xmlns:xacro="http://www.ros.org/wiki/xacro">
  <xacro:macro name="m" params="n">
    <link name="${n}_a"/>
    <link name="${n}_b"/>
  </xacro:macro>
  <xacro:m n="x"/>
</robot>
