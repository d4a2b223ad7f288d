<?xml version="1.0"?>
<!-- A differential-drive base: the wheel macro takes its mounting pose as a
     block (*origin), the caster takes arbitrary extra content (**extras). -->
<robot xmlns:xacro="http://www.ros.org/wiki/xacro" name="diff_bot">

  <xacro:property name="base_length" value="0.42"/>
  <xacro:property name="base_width" value="0.31"/>
  <xacro:property name="base_height" value="0.12"/>
  <xacro:property name="wheel_radius" value="0.0635"/>
  <xacro:property name="wheel_width" value="0.04"/>
  <xacro:property name="wheel_mass" value="0.5"/>

  <link name="base_link">
    <visual>
      <geometry><box size="${base_length} ${base_width} ${base_height}"/></geometry>
    </visual>
    <collision>
      <geometry><box size="${base_length} ${base_width} ${base_height}"/></geometry>
    </collision>
  </link>

  <xacro:macro name="wheel" params="side reflect *origin">
    <link name="${side}_wheel">
      <visual>
        <origin xyz="0 0 0" rpy="${pi/2} 0 0"/>
        <geometry><cylinder radius="${wheel_radius}" length="${wheel_width}"/></geometry>
      </visual>
      <inertial>
        <mass value="${wheel_mass}"/>
        <inertia ixx="${wheel_mass*(3*wheel_radius**2 + wheel_width**2)/12}" ixy="0" ixz="0"
                 iyy="${wheel_mass*wheel_radius**2/2}" iyz="0"
                 izz="${wheel_mass*(3*wheel_radius**2 + wheel_width**2)/12}"/>
      </inertial>
    </link>
    <joint name="${side}_wheel_joint" type="continuous">
      <parent link="base_link"/>
      <child link="${side}_wheel"/>
      <xacro:insert_block name="origin"/>
      <axis xyz="0 ${reflect} 0"/>
    </joint>
  </xacro:macro>

  <xacro:macro name="caster" params="name x **extras">
    <link name="${name}">
      <visual><geometry><sphere radius="${wheel_radius/2}"/></geometry></visual>
    </link>
    <joint name="${name}_joint" type="fixed">
      <parent link="base_link"/>
      <child link="${name}"/>
      <origin xyz="${x} 0 ${-base_height/2}"/>
    </joint>
    <gazebo reference="${name}">
      <xacro:insert_block name="extras"/>
    </gazebo>
  </xacro:macro>

  <xacro:wheel side="left" reflect="1">
    <origin xyz="0 ${base_width/2 + wheel_width/2} ${-base_height/2}" rpy="0 0 0"/>
  </xacro:wheel>
  <xacro:wheel side="right" reflect="-1">
    <origin xyz="0 ${-(base_width/2 + wheel_width/2)} ${-base_height/2}" rpy="0 0 0"/>
  </xacro:wheel>

  <xacro:caster name="front_caster" x="${base_length/2 - 0.03}">
    <extras>
      <mu1>0.0</mu1>
      <mu2>0.0</mu2>
      <material>Gazebo/Grey</material>
    </extras>
  </xacro:caster>
</robot>
