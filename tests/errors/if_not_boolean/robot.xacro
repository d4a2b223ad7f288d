<?xml version="1.0"?>
<robot name="r" xmlns:xacro="http://www.ros.org/wiki/xacro">
  <xacro:property name="mode" value="sim"/>
  <xacro:if value="${mode}">
    <link name="sim"/>
  </xacro:if>
</robot>
