<?xml version="1.0"?>
<robot name="r" xmlns:xacro="http://www.ros.org/wiki/xacro">
  <xacro:arg name="use_gpu" default="false"/>
  <xacro:if value="$(arg use_gpu)">
    <link name="gpu"/>
  </xacro:if>
</robot>
