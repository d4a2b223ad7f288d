<?xml version="1.0"?>
<!-- A three-joint arm: every segment is the same macro with its own length.
     Inertias are computed from mass and size. -->
<robot xmlns:xacro="http://www.ros.org/wiki/xacro" name="three_dof_arm">

  <xacro:property name="density" value="2700"/>  <!-- aluminium, kg/m^3 -->
  <xacro:property name="link_radius" value="0.04"/>
  <xacro:property name="effort" value="50"/>
  <xacro:property name="velocity" value="${radians(90)}"/>

  <!-- a solid cylinder along z, starting at the link frame -->
  <xacro:macro name="arm_segment" params="name length radius:=${link_radius} colour:=grey">
    <xacro:property name="mass" value="${density * pi * radius**2 * length}"/>
    <link name="${name}">
      <visual>
        <origin xyz="0 0 ${length/2}" rpy="0 0 0"/>
        <geometry><cylinder radius="${radius}" length="${length}"/></geometry>
        <material name="${colour}"/>
      </visual>
      <collision>
        <origin xyz="0 0 ${length/2}" rpy="0 0 0"/>
        <geometry><cylinder radius="${radius}" length="${length}"/></geometry>
      </collision>
      <inertial>
        <origin xyz="0 0 ${length/2}"/>
        <mass value="${mass}"/>
        <inertia ixx="${mass*(3*radius**2 + length**2)/12}" ixy="0" ixz="0"
                 iyy="${mass*(3*radius**2 + length**2)/12}" iyz="0"
                 izz="${mass*radius**2/2}"/>
      </inertial>
    </link>
  </xacro:macro>

  <xacro:macro name="revolute" params="name parent child z axis:='0 1 0' lower:=${-pi/2} upper:=${pi/2}">
    <joint name="${name}" type="revolute">
      <parent link="${parent}"/>
      <child link="${child}"/>
      <origin xyz="0 0 ${z}" rpy="0 0 0"/>
      <axis xyz="${axis}"/>
      <limit lower="${lower}" upper="${upper}" effort="${effort}" velocity="${velocity}"/>
    </joint>
  </xacro:macro>

  <material name="grey"><color rgba="0.6 0.6 0.6 1"/></material>
  <material name="orange"><color rgba="1.0 0.5 0.0 1"/></material>

  <link name="world"/>
  <xacro:arm_segment name="base_link" length="0.1" radius="0.08"/>
  <joint name="world_fixed" type="fixed">
    <parent link="world"/>
    <child link="base_link"/>
  </joint>

  <xacro:arm_segment name="shoulder_link" length="0.3" colour="orange"/>
  <xacro:arm_segment name="elbow_link" length="0.25"/>
  <xacro:arm_segment name="wrist_link" length="0.1" radius="0.03" colour="orange"/>

  <xacro:revolute name="base_yaw" parent="base_link" child="shoulder_link" z="0.1"
                  axis="0 0 1" lower="${-pi}" upper="${pi}"/>
  <xacro:revolute name="shoulder_pitch" parent="shoulder_link" child="elbow_link" z="0.3"/>
  <xacro:revolute name="elbow_pitch" parent="elbow_link" child="wrist_link" z="0.25"
                  lower="0" upper="${radians(135)}"/>
</robot>
