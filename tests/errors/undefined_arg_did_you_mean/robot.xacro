<?xml version="1.0"?>
<robot name="r" xmlns:xacro="http://www.ros.org/wiki/xacro">
  <xacro:arg name="use_sim" default="true"/>
  <xacro:if value="$(arg use_sym)">
    <link name="sim"/>
  </xacro:if>
</robot>
