<?xml version="1.0"?>
<robot name="r" xmlns:xacro="http://www.ros.org/wiki/xacro">
  <link name="l">
    <xacro:if value="1">
      <xacro:attribute name="lost" value="1"/>
    </xacro:if>
  </link>
</robot>
