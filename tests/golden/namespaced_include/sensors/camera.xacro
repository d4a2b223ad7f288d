<?xml version="1.0"?>
<!-- A camera module: its properties and macros live in the namespace the
     including file chooses, so they cannot clash with the robot's own names. -->
<robot xmlns:xacro="http://www.ros.org/wiki/xacro">
  <xacro:property name="width" value="0.03"/>
  <xacro:property name="fov" value="${radians(69.4)}"/>
  <xacro:property name="frame_suffix" value="_optical_frame"/>

  <xacro:macro name="camera" params="name parent *origin">
    <link name="${name}_link">
      <visual><geometry><box size="${width} 0.09 0.025"/></geometry></visual>
    </link>
    <joint name="${name}_joint" type="fixed">
      <parent link="${parent}"/>
      <child link="${name}_link"/>
      <xacro:insert_block name="origin"/>
    </joint>
    <link name="${name}${frame_suffix}"/>
    <joint name="${name}_optical_joint" type="fixed">
      <parent link="${name}_link"/>
      <child link="${name}${frame_suffix}"/>
      <origin xyz="0 0 0" rpy="${-pi/2} 0 ${-pi/2}"/>
    </joint>
    <gazebo reference="${name}_link">
      <sensor name="${name}" type="camera">
        <camera><horizontal_fov>${fov}</horizontal_fov></camera>
      </sensor>
    </gazebo>
  </xacro:macro>
</robot>
