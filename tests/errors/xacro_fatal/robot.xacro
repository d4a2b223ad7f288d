<?xml version="1.0"?>
<robot name="r" xmlns:xacro="http://www.ros.org/wiki/xacro">
  <xacro:arg name="side" default="middle"/>
  <xacro:property name="side" value="$(arg side)"/>
  <xacro:if value="${side not in ['left', 'right']}">
    ${xacro.fatal('side must be left or right, got ' + side)}
  </xacro:if>
</robot>
