<?xml version="1.0"?>
<robot name="r" xmlns:xacro="http://www.ros.org/wiki/xacro">
  <xacro:arg name="a" default="1"/>
  <!-- before b: removed -->
  <xacro:arg name="b" default="$(arg a)2"/>
  <!-- before the macros, after a blank line: kept -->

  <xacro:macro name="m1" params="x"><l name="m1_${x}"/></xacro:macro>
  <!-- between macros: removed -->
  <xacro:macro name="m2" params="x">
    <xacro:macro name="inner" params="y"><i name="${y}"/></xacro:macro>
    <!-- in the body, before the call: removed -->
    <xacro:inner y="${x}"/>
    <!-- in the body, last: kept -->
  </xacro:macro><xacro:arg name="c" default="3"/>
  <!-- before the calls: removed -->
  <xacro:m1 x="$(arg b)"/>
  <xacro:m2 x="$(arg c)"/>
  <xacro:arg name="d" default="4"/>
  <!-- trailing: kept -->
  <x v="$(arg d)"/>
</robot>
