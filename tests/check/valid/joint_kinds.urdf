<?xml version="1.0"?>
<!-- Every joint type; continuous, floating and planar need no limit; a fixed joint's axis is not read;
     a mimic joint; the root is 'world' (Gazebo does not need it to have mass). -->
<robot name="kinds">
  <link name="world"/>
  <link name="body">
    <inertial>
      <mass value="1"/>
      <inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/>
    </inertial>
  </link>
  <link name="wheel">
    <inertial>
      <mass value="0.5"/>
      <inertia ixx="0.001" ixy="0" ixz="0" iyy="0.001" iyz="0" izz="0.001"/>
    </inertial>
  </link>
  <link name="follower">
    <inertial>
      <mass value="0.5"/>
      <inertia ixx="0.001" ixy="0" ixz="0" iyy="0.001" iyz="0" izz="0.001"/>
    </inertial>
  </link>
  <link name="puck">
    <inertial>
      <mass value="0.5"/>
      <inertia ixx="0.001" ixy="0" ixz="0" iyy="0.001" iyz="0" izz="0.002"/>
    </inertial>
  </link>
  <link name="camera_frame"/>
  <joint name="float" type="floating">
    <parent link="world"/>
    <child link="body"/>
  </joint>
  <joint name="spin" type="continuous">
    <parent link="body"/>
    <child link="wheel"/>
    <axis xyz="0 1 0"/>
  </joint>
  <joint name="copy" type="continuous">
    <parent link="body"/>
    <child link="follower"/>
    <axis xyz="0 1 0"/>
    <mimic joint="spin" multiplier="-1" offset="0"/>
  </joint>
  <joint name="glide" type="planar">
    <parent link="body"/>
    <child link="puck"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="camera" type="fixed">
    <parent link="body"/>
    <child link="camera_frame"/>
    <axis xyz="not read for fixed joints"/>
  </joint>
</robot>
