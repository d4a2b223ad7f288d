<?xml version="1.0"?>
<robot name="r" xmlns:xacro="http://www.ros.org/wiki/xacro">
  <xacro:property name="a" value="1"/>
  <xacro:property name="b" value="2"/>
  <!-- before c: removed -->
  <xacro:property name="c" value="${a + b}"/>
  <!-- before d, after a blank line: kept -->

  <xacro:property name="d" value="4"/><xacro:property name="ee" value="5"/>
  <!-- before the macro: removed -->
  <xacro:macro name="m" params="x">
    <xacro:property name="y" value="${x * 2}"/>
    <!-- in the body, before z: removed -->
    <xacro:property name="z" value="${y + 1}"/>
    <!-- in the body, before the element: kept -->
    <link name="l${z}"/>
    <xacro:property name="w" value="${z}"/>
    <!-- last in the body: kept -->
  </xacro:macro>
  <xacro:m x="${c}"/>
  <!-- between calls: removed -->
  <xacro:m x="${d}"/>
  <xacro:if value="${ee == 5}">
    <xacro:property name="f" value="6"/>
    <!-- in the if: removed -->
    <xacro:property name="g" value="7"/>
    <joint name="j${f}${g}"/>
  </xacro:if>
  <xacro:property name="h" value="8"/>
  <!-- trailing: kept -->
  <x v="${h}"/>
</robot>
