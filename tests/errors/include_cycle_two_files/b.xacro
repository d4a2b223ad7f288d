<?xml version="1.0"?>
<robot name="b" xmlns:xacro="http://www.ros.org/wiki/xacro">
  <link name="b"/>
  <xacro:include filename="robot.xacro"/>
</robot>
