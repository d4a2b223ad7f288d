<?xml version="1.0"?>
<!--
  Gurdy: a round head with three identical legs (M1, M2, M3) spaced 120 degrees
  apart. Each leg is an upper leg, a lower leg and a spherical foot.

  Generate the URDF with:   xacro gurdy.urdf.xacro > gurdy.urdf
-->
<robot xmlns:xacro="http://www.ros.org/wiki/xacro" name="gurdy">

  <!-- ============================ Constants ============================ -->

  <!-- Every Gurdy link has the same mass. -->
  <xacro:property name="m" value="0.01"/>

  <!-- Part sizes (metres). The meshes in ../meshes are built with the same
       numbers by ../tools/make_meshes.py. -->
  <xacro:property name="base_size" value="0.01"/>
  <xacro:property name="head_radius" value="0.05"/>
  <xacro:property name="head_length" value="0.04"/>
  <xacro:property name="upperleg_radius" value="0.0025"/>
  <xacro:property name="upperleg_length" value="0.06"/>
  <xacro:property name="lowerleg_radius" value="0.0015"/>
  <xacro:property name="lowerleg_length" value="0.06"/>
  <xacro:property name="foot_radius" value="0.008"/>

  <!-- Cylinders start at their link frame and run along +z, so the centre of
       mass and the collision shape sit half a length up. -->
  <xacro:property name="head_z_origin" value="${head_length/2}"/>
  <xacro:property name="upperleg_z_origin" value="${upperleg_length/2}"/>
  <xacro:property name="lowerleg_z_origin" value="${lowerleg_length/2}"/>

  <!-- Number of legs: hip motors are 1..leg_count, knee motors follow. -->
  <xacro:property name="leg_count" value="3"/>

  <!-- The hips sit on a circle under the head. -->
  <xacro:property name="hip_radius" value="0.025"/>
  <xacro:property name="hip_z" value="-0.008"/>
  <!-- The lower leg is hinged beside the top end of the upper leg. -->
  <xacro:property name="knee_offset" value="0.0095"/>

  <!-- Joint limits (rad, N m, rad/s). -->
  <xacro:property name="hip_lower" value="-1.55"/>
  <xacro:property name="hip_upper" value="0.0"/>
  <xacro:property name="knee_lower" value="-2.9"/>
  <xacro:property name="knee_upper" value="${pi/2}"/>
  <xacro:property name="joint_effort" value="1.0"/>
  <xacro:property name="joint_velocity" value="0.005"/>

  <xacro:property name="mesh_path" value="package://gurdy_description/meshes"/>

  <xacro:include filename="gurdy_materials.xacro"/>
  <xacro:include filename="gurdy.gazebo.xacro"/>

  <!-- The control plugin goes first, before any link or joint. -->
  <xacro:gazebo_ros_control namespace="/gurdy"/>

  <!-- ============================== Macros ============================== -->

  <!-- Solid cylinder along z: ixx = iyy = m (3 r^2 + h^2) / 12, izz = m r^2 / 2.
       *origin is the centre of mass in the link frame. -->
  <xacro:macro name="cylinder_inertial" params="mass radius length *origin">
    <inertial>
      <xacro:insert_block name="origin"/>
      <mass value="${mass}"/>
      <inertia ixx="${mass/12.0*(3*radius*radius + length*length)}" ixy="0.0" ixz="0.0"
               iyy="${mass/12.0*(3*radius*radius + length*length)}" iyz="0.0"
               izz="${mass*radius*radius/2.0}"/>
    </inertial>
  </xacro:macro>

  <!-- Solid sphere: ixx = iyy = izz = 2 m r^2 / 5. -->
  <xacro:macro name="sphere_inertial" params="mass radius *origin">
    <inertial>
      <xacro:insert_block name="origin"/>
      <mass value="${mass}"/>
      <inertia ixx="${2.0/5.0*mass*radius*radius}" ixy="0.0" ixz="0.0"
               iyy="${2.0/5.0*mass*radius*radius}" iyz="0.0"
               izz="${2.0/5.0*mass*radius*radius}"/>
    </inertial>
  </xacro:macro>

  <xacro:macro name="default_origin">
    <origin xyz="0 0 0" rpy="0 0 0"/>
  </xacro:macro>

  <xacro:macro name="mesh_geometry" params="name">
    <geometry>
      <mesh filename="${mesh_path}/${name}.stl"/>
    </geometry>
  </xacro:macro>

  <!-- One leg segment: a cylinder hanging from its link frame. -->
  <xacro:macro name="leg_segment_link" params="name radius length mesh">
    <link name="${name}">
      <xacro:cylinder_inertial mass="${m}" radius="${radius}" length="${length}">
        <origin xyz="0 0 ${length/2}" rpy="0 0 0"/>
      </xacro:cylinder_inertial>
      <collision>
        <origin xyz="0 0 ${length/2}" rpy="0 0 0"/>
        <geometry>
          <cylinder radius="${radius}" length="${length}"/>
        </geometry>
      </collision>
      <visual>
        <xacro:default_origin/>
        <xacro:mesh_geometry name="${mesh}"/>
      </visual>
    </link>
  </xacro:macro>

  <!-- Effort-controlled motor on one joint: transmission tran<number>
       drives actuator motor<number>. -->
  <xacro:macro name="leg_transmission" params="number joint">
    <transmission name="tran${number}">
      <type>transmission_interface/SimpleTransmission</type>
      <joint name="${joint}">
        <hardwareInterface>EffortJointInterface</hardwareInterface>
      </joint>
      <actuator name="motor${number}">
        <hardwareInterface>EffortJointInterface</hardwareInterface>
        <mechanicalReduction>1</mechanicalReduction>
      </actuator>
    </transmission>
  </xacro:macro>

  <!-- A whole leg M<number>: hip joint, upper leg, knee joint, lower leg,
       fixed foot, the foot's Gazebo contact and both transmissions.
       number: 1, 2 or 3.  colour: Gazebo colour of the foot (Red, Green, Blue).
       *origin: where the hip sits on the head (block parameter). -->
  <xacro:macro name="gurdy_leg" params="number colour *origin">

    <joint name="head_upperlegM${number}_joint" type="revolute">
      <parent link="head_link"/>
      <child link="upperleg_M${number}_link"/>
      <xacro:insert_block name="origin"/>
      <limit lower="${hip_lower}" upper="${hip_upper}" effort="${joint_effort}" velocity="${joint_velocity}"/>
      <axis xyz="0 1 0"/>
    </joint>

    <xacro:leg_segment_link name="upperleg_M${number}_link"
                            radius="${upperleg_radius}" length="${upperleg_length}"
                            mesh="gurdy_upperleg"/>

    <joint name="upperlegM${number}_lowerlegM${number}_joint" type="revolute">
      <parent link="upperleg_M${number}_link"/>
      <child link="lowerleg_M${number}_link"/>
      <origin xyz="0 ${knee_offset} ${upperleg_length}" rpy="0 0 ${pi}"/>
      <limit lower="${knee_lower}" upper="${knee_upper}" effort="${joint_effort}" velocity="${joint_velocity}"/>
      <axis xyz="0 1 0"/>
    </joint>

    <xacro:leg_segment_link name="lowerleg_M${number}_link"
                            radius="${lowerleg_radius}" length="${lowerleg_length}"
                            mesh="gurdy_lowerleg"/>

    <joint name="basefoot_peg_M${number}_basefoot_peg_M${number}_joint_joint" type="fixed">
      <parent link="lowerleg_M${number}_link"/>
      <child link="footM${number}_link"/>
      <origin xyz="0 0 ${lowerleg_length}" rpy="0 0 0"/>
    </joint>

    <link name="footM${number}_link">
      <xacro:sphere_inertial mass="${m}" radius="${foot_radius}">
        <xacro:default_origin/>
      </xacro:sphere_inertial>
      <collision>
        <xacro:default_origin/>
        <geometry>
          <sphere radius="${foot_radius}"/>
        </geometry>
      </collision>
      <visual>
        <xacro:default_origin/>
        <xacro:mesh_geometry name="gurdy_foot"/>
        <material name="${colour.lower()}"/>
      </visual>
    </link>

    <xacro:gazebo_contact link="footM${number}_link" kp="1000.0" kd="1000.0"
                          material="Gazebo/${colour}"/>

    <!-- With three legs: hip motors 1..3, knee motors 4..6. -->
    <xacro:leg_transmission number="${number}" joint="head_upperlegM${number}_joint"/>
    <xacro:leg_transmission number="${number + leg_count}" joint="upperlegM${number}_lowerlegM${number}_joint"/>

  </xacro:macro>

  <!-- ============================== Links ============================== -->

  <!-- base_link carries no inertia: KDL does not accept inertia on the root. -->
  <link name="base_link">
    <collision>
      <xacro:default_origin/>
      <geometry>
        <box size="${base_size} ${base_size} ${base_size}"/>
      </geometry>
    </collision>
    <visual>
      <origin xyz="0 0 ${base_size}" rpy="0 0 0"/>
      <geometry>
        <box size="${base_size} ${base_size} ${base_size}"/>
      </geometry>
    </visual>
  </link>

  <link name="head_link">
    <xacro:cylinder_inertial mass="${m}" radius="${head_radius}" length="${head_length}">
      <origin xyz="0 0 ${head_z_origin}" rpy="0 0 0"/>
    </xacro:cylinder_inertial>
    <collision>
      <origin xyz="0 0 ${head_z_origin}" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="${head_radius}" length="${head_length}"/>
      </geometry>
    </collision>
    <visual>
      <xacro:default_origin/>
      <xacro:mesh_geometry name="gurdy_head"/>
    </visual>
  </link>

  <xacro:gazebo_contact link="head_link"/>

  <joint name="fixed" type="fixed">
    <parent link="base_link"/>
    <child link="head_link"/>
  </joint>

  <!-- The three legs, 120 degrees apart. Each hip is turned upside down
       (roll = pi) and its yaw points the leg outwards. -->
  <xacro:gurdy_leg number="1" colour="Red">
    <origin xyz="${-hip_radius*sqrt(3)/2} ${-hip_radius/2} ${hip_z}" rpy="${pi} 0 ${pi/6}"/>
  </xacro:gurdy_leg>

  <xacro:gurdy_leg number="2" colour="Green">
    <origin xyz="${hip_radius*sqrt(3)/2} ${-hip_radius/2} ${hip_z}" rpy="${pi} 0 ${5*pi/6}"/>
  </xacro:gurdy_leg>

  <xacro:gurdy_leg number="3" colour="Blue">
    <origin xyz="0 ${hip_radius} ${hip_z}" rpy="${pi} 0 ${-pi/2}"/>
  </xacro:gurdy_leg>

  <xacro:gazebo_imu namespace="/gurdy" body="base_link"/>

</robot>
