<?xml version="1.0"?>
<!-- Materials: a robot-level one after its first use (parsers read them first), one defined inline
     and used by name later, the same inline definition repeated, a texture; a mesh relative to the file. -->
<robot name="materials">
  <link name="base">
    <inertial>
      <mass value="1"/>
      <inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/>
    </inertial>
    <visual>
      <geometry>
        <mesh filename="meshes/part.stl" scale="0.001 0.001 0.001"/>
      </geometry>
      <material name="black"/>
    </visual>
    <visual>
      <geometry>
        <sphere radius="0.1"/>
      </geometry>
      <material name="orange">
        <color rgba="1 0.5 0 1"/>
      </material>
    </visual>
  </link>
  <link name="lid">
    <inertial>
      <mass value="0.1"/>
      <inertia ixx="0.001" ixy="0" ixz="0" iyy="0.001" iyz="0" izz="0.001"/>
    </inertial>
    <visual>
      <geometry>
        <cylinder radius="0.1" length="0.01"/>
      </geometry>
      <material name="orange"/>
    </visual>
    <visual>
      <geometry>
        <box size="0.1 0.1 0.01"/>
      </geometry>
      <material name="orange">
        <color rgba="1 0.5 0 1"/>
      </material>
    </visual>
  </link>
  <joint name="hinge" type="revolute">
    <parent link="base"/>
    <child link="lid"/>
    <axis xyz="1 0 0"/>
    <limit lower="0" upper="1.57" effort="1" velocity="1"/>
  </joint>
  <material name="black">
    <color rgba="0 0 0 1"/>
  </material>
</robot>
