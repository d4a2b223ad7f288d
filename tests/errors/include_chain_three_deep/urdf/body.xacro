<?xml version="1.0"?>
<robot name="body" xmlns:xacro="http://www.ros.org/wiki/xacro">
  <xacro:include filename="sensors.xacro"/>
</robot>
