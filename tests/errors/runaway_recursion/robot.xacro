<?xml version="1.0"?>
<robot name="r" xmlns:xacro="http://www.ros.org/wiki/xacro">
  <xacro:macro name="chain" params="n">
    <link name="link_${n}"/>
    <xacro:chain n="${n + 1}"/>
  </xacro:macro>
  <xacro:chain n="0"/>
</robot>
