<?xml version="1.0"?>
<robot name="r" xmlns:xacro="http://www.ros.org/wiki/xacro">
  <!-- kept before element -->
  <xacro:element xacro:name="made"/>
</robot>
