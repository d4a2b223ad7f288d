<?xml version="1.0"?>
<!-- A plain URDF without any xacro: xacro only re-indents it, sorts the
     attributes and adds its banner. -->
<robot name="plain_bot">
  <material name="blue">
    <color rgba="0 0 0.8 1"/>
  </material>

  <link name="base_link">
    <visual>
      <geometry>
        <cylinder length="0.6" radius="0.2"/>
      </geometry>
      <material name="blue"/>
    </visual>
    <collision>
      <geometry><cylinder radius="0.2" length="0.6"/></geometry>
    </collision>
  </link>

  <link name="right_leg">
    <visual>
      <geometry>
        <box size="0.6 0.1 0.2"/>
      </geometry>
      <origin xyz="0 0 -0.3" rpy="0 1.57075 0"/>
    </visual>
  </link>

  <joint name="base_to_right_leg" type="fixed">
    <parent link="base_link"/>
    <child link="right_leg"/>
    <origin xyz="0 -0.22 0.25"/>
  </joint>

  <gazebo reference="base_link">
    <material>Gazebo/Blue</material>
    <!-- the plugin's parameters are plain text -->
    <plugin name="p3d" filename="libgazebo_ros_p3d.so">
      <frameName>world</frameName>
      <topicName>ground_truth &amp; odom</topicName>
    </plugin>
  </gazebo>
</robot>
