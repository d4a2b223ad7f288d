<?xml version="1.0"?>
<robot name="r" xmlns:xacro="http://www.ros.org/wiki/xacro">
  <xacro:macro name="ping" params="n">
    <xacro:pong n="${n}"/>
  </xacro:macro>
  <xacro:macro name="pong" params="n">
    <xacro:ping n="${n}"/>
  </xacro:macro>
  <xacro:ping n="0"/>
</robot>
