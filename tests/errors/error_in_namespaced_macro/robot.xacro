<?xml version="1.0"?>
<robot name="r" xmlns:xacro="http://www.ros.org/wiki/xacro">
  <xacro:include filename="arm.xacro" ns="arm"/>
  <xacro:arm.segment n="1"/>
</robot>
