<?xml version="1.0"?>
<robot xmlns:xacro="http://www.ros.org/wiki/xacro">
  <!-- relative paths in an included file are taken from that file's folder -->
  <xacro:include filename="finger.xacro"/>
  <xacro:property name="gripper" value="${xacro.load_yaml('$(find arm_parts)/config/gripper.yaml')}"/>
  <xacro:macro name="gripper" params="parent">
    <link name="palm"/>
    <joint name="palm_joint" type="fixed">
      <parent link="${parent}"/>
      <child link="palm"/>
    </joint>
    <xacro:finger side="left" y="${gripper.finger_gap/2}"/>
    <xacro:finger side="right" y="${-gripper.finger_gap/2}"/>
  </xacro:macro>
</robot>
