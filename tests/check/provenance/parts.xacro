<?xml version="1.0"?>
<!-- Macros for robot.urdf.xacro. Lines marked `body: NAME` are where the seeded defect NAME
     is written; robot.urdf.xacro marks the call that triggers it with `call: NAME`. -->
<robot xmlns:xacro="http://www.ros.org/wiki/xacro">

  <xacro:macro name="box_link" params="name mass size">
    <link name="${name}">
      <inertial>
        <mass value="${mass}"/>  <!-- body: mass -->
        <inertia ixx="${mass*size*size/6}" ixy="0" ixz="0" iyy="${mass*size*size/6}" iyz="0"
                 izz="${mass*size*size/6}"/>
      </inertial>
      <visual>
        <geometry>
          <box size="${size} ${size} ${size}"/>
        </geometry>
      </visual>
    </link>
  </xacro:macro>

  <xacro:macro name="hinge" params="name parent child lower upper">
    <joint name="${name}" type="revolute">
      <parent link="${parent}"/>
      <child link="${child}"/>  <!-- body: child -->
      <axis xyz="0 0 1"/>
      <limit lower="${lower}" upper="${upper}" effort="1" velocity="1"/>  <!-- body: limit -->
    </joint>
  </xacro:macro>

  <!-- A macro that calls the two above: its defects sit two macro frames deep. -->
  <xacro:macro name="segment" params="name parent mass">
    <xacro:box_link name="${name}" mass="${mass}" size="0.1"/>  <!-- body: segment -->
    <xacro:hinge name="${name}_joint" parent="${parent}" child="${name}" lower="-1" upper="1"/>
  </xacro:macro>

</robot>
