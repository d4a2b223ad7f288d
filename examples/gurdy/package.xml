<?xml version="1.0"?>
<?xml-model href="http://download.ros.org/schema/package_format3.xsd" schematypens="http://www.w3.org/2001/XMLSchema"?>
<package format="3">
  <name>gurdy_description</name>
  <version>0.1.0</version>
  <description>
    Xacro description of Gurdy, a small three-legged robot: a round head and three
    identical legs, each with an upper leg, a lower leg and a foot. Example package
    of xacrokit; builds with catkin (ROS 1) or ament_cmake (ROS 2).
  </description>
  <maintainer email="xacrokit@example.org">xacrokit developers</maintainer>
  <license>BSD-3-Clause</license>

  <buildtool_depend condition="$ROS_VERSION == 1">catkin</buildtool_depend>
  <buildtool_depend condition="$ROS_VERSION == 2">ament_cmake</buildtool_depend>

  <exec_depend>xacro</exec_depend>
  <exec_depend>robot_state_publisher</exec_depend>
  <exec_depend>joint_state_publisher</exec_depend>
  <exec_depend condition="$ROS_VERSION == 1">gazebo_ros</exec_depend>
  <exec_depend condition="$ROS_VERSION == 2">joint_state_publisher_gui</exec_depend>
  <exec_depend condition="$ROS_VERSION == 2">launch</exec_depend>
  <exec_depend condition="$ROS_VERSION == 2">launch_ros</exec_depend>
  <exec_depend condition="$ROS_VERSION == 2">rviz2</exec_depend>

  <export>
    <build_type condition="$ROS_VERSION == 1">catkin</build_type>
    <build_type condition="$ROS_VERSION == 2">ament_cmake</build_type>
  </export>
</package>
