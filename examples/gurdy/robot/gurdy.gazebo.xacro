<?xml version="1.0"?>
<!-- Gazebo-only parts of the Gurdy description, written as macros so that
     gurdy.urdf.xacro decides where each piece goes in the output. -->
<robot xmlns:xacro="http://www.ros.org/wiki/xacro">

  <!-- Friction used on every part that touches the ground. -->
  <xacro:property name="gazebo_mu" value="10.0"/>

  <!-- ros_control plugin. Emit it before the links and joints: if it comes
       after them the controller spawner may not find the controller_manager. -->
  <xacro:macro name="gazebo_ros_control" params="namespace">
    <gazebo>
      <plugin name="gazebo_ros_control" filename="libgazebo_ros_control.so">
        <robotNamespace>${namespace}</robotNamespace>
      </plugin>
    </gazebo>
  </xacro:macro>

  <!-- Contact properties of one link. kp, kd and material are optional:
       leave them out and the tag is not written. -->
  <xacro:macro name="gazebo_contact" params="link mu:=${gazebo_mu} kp:='' kd:='' material:=''">
    <gazebo reference="${link}">
      <xacro:if value="${kp != ''}">
        <kp>${kp}</kp>
      </xacro:if>
      <xacro:if value="${kd != ''}">
        <kd>${kd}</kd>
      </xacro:if>
      <mu1>${mu}</mu1>
      <mu2>${mu}</mu2>
      <xacro:if value="${material != ''}">
        <material>${material}</material>
      </xacro:if>
    </gazebo>
  </xacro:macro>

  <!-- IMU attached to body: publishes sensor_msgs/Imu on <namespace>/imu/data. -->
  <xacro:macro name="gazebo_imu" params="namespace body rate:=5.0">
    <gazebo>
      <plugin name="gazebo_ros_imu_controller" filename="libgazebo_ros_imu.so">
        <robotNamespace>${namespace}</robotNamespace>
        <topicName>imu/data</topicName>
        <serviceName>imu/service</serviceName>
        <bodyName>${body}</bodyName>
        <gaussianNoise>0</gaussianNoise>
        <rpyOffsets>0 0 0</rpyOffsets>
        <updateRate>${rate}</updateRate>
        <alwaysOn>true</alwaysOn>
      </plugin>
    </gazebo>
  </xacro:macro>

</robot>
