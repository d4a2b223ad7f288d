<?xml version="1.0"?>
<!-- Parts from another ROS package, found with $(find arm_parts)
     (ROS_PACKAGE_PATH or the ament index tells where it is). -->
<robot xmlns:xacro="http://www.ros.org/wiki/xacro" name="gripper_bot">
  <xacro:include filename="$(find arm_parts)/urdf/gripper.xacro"/>
  <link name="base_link"/>
  <xacro:gripper parent="base_link"/>
</robot>
