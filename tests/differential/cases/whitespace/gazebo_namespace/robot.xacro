<?xml version="1.0"?>
<robot name="r" xmlns:xacro="http://www.ros.org/wiki/xacro" xmlns:gazebo="http://gazebosim.org/gazebo">
  <gazebo:plugin name="p"><gazebo:param>1</gazebo:param></gazebo:plugin>
</robot>
