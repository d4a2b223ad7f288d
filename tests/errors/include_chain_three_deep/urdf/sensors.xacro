<?xml version="1.0"?>
<robot name="sensors" xmlns:xacro="http://www.ros.org/wiki/xacro">
  <xacro:include filename="camera.xacro"/>
</robot>
