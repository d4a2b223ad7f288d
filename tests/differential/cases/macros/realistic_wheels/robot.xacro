<?xml version="1.0"?>
<robot name="r" xmlns:xacro="http://www.ros.org/wiki/xacro">
  <xacro:property name="wheel_radius" value="0.05"/>
  <xacro:property name="wheel_width" value="0.02"/>
  <xacro:macro name="wheel" params="prefix reflect *joint_origin">
    <link name="${prefix}_wheel">
      <visual>
        <origin xyz="0 0 0" rpy="${pi/2} 0 0"/>
        <geometry>
          <cylinder radius="${wheel_radius}" length="${wheel_width}"/>
        </geometry>
      </visual>
      <inertial>
        <mass value="0.5"/>
        <inertia ixx="${0.5 * wheel_radius**2 / 12}" ixy="0" ixz="0" iyy="${reflect * 0.001}" iyz="0" izz="0.001"/>
      </inertial>
    </link>
    <joint name="${prefix}_wheel_joint" type="continuous">
      <parent link="base_link"/>
      <child link="${prefix}_wheel"/>
      <xacro:insert_block name="joint_origin"/>
      <axis xyz="0 ${reflect} 0"/>
    </joint>
  </xacro:macro>
  <link name="base_link"/>
  <!-- left wheel -->
  <xacro:wheel prefix="left" reflect="1">
    <origin xyz="0 ${wheel_width * 5} 0"/>
  </xacro:wheel>
  <!-- right wheel -->
  <xacro:wheel prefix="right" reflect="-1">
    <origin xyz="0 ${-wheel_width * 5} 0"/>
  </xacro:wheel>
</robot>
