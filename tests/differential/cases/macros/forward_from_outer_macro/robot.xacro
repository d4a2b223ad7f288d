<?xml version="1.0"?>
<robot name="r" xmlns:xacro="http://www.ros.org/wiki/xacro">
  <xacro:macro name="inner" params="p:=^">
    <x p="${p}"/>
  </xacro:macro>
  <xacro:macro name="outer" params="p">
    <xacro:inner/>
  </xacro:macro>
  <xacro:outer p="from_outer"/>
</robot>
