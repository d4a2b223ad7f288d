<?xml version="1.0"?>
<robot name="r" xmlns:xacro="http://www.ros.org/wiki/xacro">
  <xacro:if condition="true">
    <link name="l"/>
  </xacro:if>
</robot>
