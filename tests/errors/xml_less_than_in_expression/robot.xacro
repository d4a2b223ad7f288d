<?xml version="1.0"?>
<robot name="r" xmlns:xacro="http://www.ros.org/wiki/xacro">
  <xacro:property name="r" value="0.1"/>
  <xacro:if value="${r < 0.2}">
    <link name="small"/>
  </xacro:if>
</robot>
