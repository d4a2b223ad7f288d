<?xml version="1.0"?>
<!-- Seeded defects, each made by a call here and written in a macro body in parts.xacro. -->
<robot xmlns:xacro="http://www.ros.org/wiki/xacro" name="seeded">
  <xacro:include filename="parts.xacro"/>

  <xacro:box_link name="base" mass="1" size="0.2"/>
  <xacro:box_link name="upper" mass="0" size="0.1"/>  <!-- call: mass -->
  <xacro:hinge name="shoulder" parent="base" child="upper" lower="1" upper="-1"/>  <!-- call: limit -->
  <xacro:box_link name="lower" mass="1" size="0.1"/>
  <xacro:hinge name="elbow" parent="upper" child="lowr" lower="-1" upper="1"/>  <!-- call: child -->
  <xacro:segment name="hand" parent="upper" mass="-2"/>  <!-- call: segment -->
</robot>
