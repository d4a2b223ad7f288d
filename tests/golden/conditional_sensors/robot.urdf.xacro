<?xml version="1.0"?>
<!-- Which sensors are mounted is chosen on the command line:
       xacro robot.urdf.xacro prefix:=robot1_ use_lidar:=true use_camera:=false lidar_count:=2 -->
<robot xmlns:xacro="http://www.ros.org/wiki/xacro" name="sensor_bot">
  <xacro:arg name="prefix" default=""/>
  <xacro:arg name="use_lidar" default="false"/>
  <xacro:arg name="use_camera" default="true"/>
  <xacro:arg name="use_imu" default="true"/>
  <xacro:arg name="lidar_count" default="1"/>

  <xacro:property name="prefix" value="$(arg prefix)"/>

  <link name="${prefix}base_link"/>

  <xacro:macro name="fixed_sensor" params="name xyz">
    <link name="${prefix}${name}_link"/>
    <joint name="${prefix}${name}_joint" type="fixed">
      <parent link="${prefix}base_link"/>
      <child link="${prefix}${name}_link"/>
      <origin xyz="${xyz}" rpy="0 0 0"/>
    </joint>
  </xacro:macro>

  <xacro:if value="$(arg use_lidar)">
    <xacro:fixed_sensor name="lidar_top" xyz="0 0 0.3"/>
    <xacro:if value="${$(arg lidar_count) > 1}">
      <xacro:fixed_sensor name="lidar_bottom" xyz="0.2 0 0.05"/>
    </xacro:if>
  </xacro:if>
  <xacro:if value="$(arg use_camera)">
    <xacro:fixed_sensor name="camera" xyz="0.25 0 0.2"/>
  </xacro:if>
  <xacro:unless value="$(arg use_camera)">
    <!-- no camera: a placeholder frame keeps the TF tree the same -->
    <xacro:fixed_sensor name="camera_placeholder" xyz="0.25 0 0.2"/>
  </xacro:unless>
  <xacro:if value="$(arg use_imu)">
    <xacro:fixed_sensor name="imu" xyz="0 0 0.02"/>
  </xacro:if>
</robot>
