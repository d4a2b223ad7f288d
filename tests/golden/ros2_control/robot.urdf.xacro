<?xml version="1.0"?>
<!-- The ros2_control tag of a 3-joint arm: the hardware plugin is chosen by an
     argument, the joints come from a list and are written by a recursive macro. -->
<robot xmlns:xacro="http://www.ros.org/wiki/xacro" name="control_arm">
  <xacro:arg name="use_sim" default="false"/>
  <xacro:arg name="prefix" default=""/>
  <xacro:property name="prefix" value="$(arg prefix)"/>
  <xacro:property name="joint_names" value="${['joint1', 'joint2', 'joint3']}"/>
  <xacro:property name="limits" value="${dict(joint1=3.14, joint2=1.57, joint3=2.0)}"/>

  <xacro:macro name="control_joints" params="names">
    <xacro:if value="${len(names) > 0}">
      <xacro:property name="name" value="${names[0]}"/>
      <joint name="${prefix}${name}">
        <command_interface name="position">
          <param name="min">${-limits[name]}</param>
          <param name="max">${limits[name]}</param>
        </command_interface>
        <state_interface name="position">
          <param name="initial_value">0.0</param>
        </state_interface>
        <state_interface name="velocity"/>
      </joint>
      <xacro:control_joints names="${names[1:]}"/>
    </xacro:if>
  </xacro:macro>

  <ros2_control name="${prefix}arm_system" type="system">
    <hardware>
      <xacro:if value="$(arg use_sim)">
        <plugin>gz_ros2_control/GazeboSimSystem</plugin>
      </xacro:if>
      <xacro:unless value="$(arg use_sim)">
        <plugin>mock_components/GenericSystem</plugin>
        <param name="calculate_dynamics">true</param>
      </xacro:unless>
    </hardware>
    <xacro:control_joints names="${joint_names}"/>
  </ros2_control>

  <xacro:if value="$(arg use_sim)">
    <gazebo>
      <plugin filename="gz_ros2_control-system" name="gz_ros2_control::GazeboSimROS2ControlPlugin">
        <parameters>config/${prefix}controllers.yaml</parameters>
      </plugin>
    </gazebo>
  </xacro:if>
</robot>
