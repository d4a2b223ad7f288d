<?xml version="1.0"?>
<robot name="r" xmlns:xacro="http://www.ros.org/wiki/xacro">
  <link name="base"/>
  <!-- the arm is disabled for now
  <link name="arm"/>
</robot>
