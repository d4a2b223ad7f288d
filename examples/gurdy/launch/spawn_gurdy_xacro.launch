<?xml version="1.0" encoding="UTF-8"?>
<!-- ROS 1: expand the xacro into robot_description, publish the TF tree and
     spawn Gurdy into a running Gazebo (start one with
     `roslaunch gazebo_ros empty_world.launch`, or set spawn:=false). -->
<launch>

  <arg name="x" default="0.0"/>
  <arg name="y" default="0.0"/>
  <arg name="z" default="0.18"/>
  <arg name="robot_name" default="gurdy"/>
  <arg name="spawn" default="true"/>
  <!-- Turn off when a controller (gazebo_ros_control) publishes /joint_states. -->
  <arg name="joint_state_publisher" default="true"/>

  <!-- The URDF is generated on the fly every time this file is launched. -->
  <param name="robot_description"
         command="$(find xacro)/xacro '$(find gurdy_description)/robot/gurdy.urdf.xacro'"/>

  <node name="joint_state_publisher" pkg="joint_state_publisher" type="joint_state_publisher"
        if="$(arg joint_state_publisher)"/>

  <node name="robot_state_publisher" pkg="robot_state_publisher" type="robot_state_publisher"
        output="screen"/>

  <!-- Ask gazebo_ros to spawn the model stored in robot_description. -->
  <node name="urdf_spawner" pkg="gazebo_ros" type="spawn_model" respawn="false" output="screen"
        if="$(arg spawn)"
        args="-urdf -x $(arg x) -y $(arg y) -z $(arg z) -model $(arg robot_name) -param robot_description"/>

</launch>
