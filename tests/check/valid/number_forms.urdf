<?xml version="1.0"?>
<!-- Numbers urdfdom accepts: leading blanks, signs, a bare dot, exponents; vectors with extra spaces. -->
<robot name="numbers">
  <link name="base">
    <inertial>
      <origin xyz="  0  0   .5 " rpy="+0 -0 0."/>
      <mass value=" 2"/>
      <inertia ixx="2E-2" ixy="0" ixz="0" iyy="+0.02" iyz="-0" izz="2e-2"/>
    </inertial>
  </link>
  <link name="slider">
    <inertial>
      <mass value="1."/>
      <inertia ixx="1e-3" ixy="0" ixz="0" iyy="1e-3" iyz="0" izz="1e-3"/>
    </inertial>
  </link>
  <joint name="slide" type="prismatic">
    <parent link="base"/>
    <child link="slider"/>
    <axis xyz="1 0 0"/>
    <limit lower="-.25" upper="0.25" effort="  100" velocity="0.5"/>
    <dynamics damping="0.1"/>
    <safety_controller k_velocity="10" soft_lower_limit="-0.2" soft_upper_limit="0.2"/>
    <calibration rising="0.0"/>
  </joint>
</robot>
