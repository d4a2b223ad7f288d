<?xml version="1.0"?>
<robot name="r" xmlns:xacro="http://www.ros.org/wiki/xacro">
  <xacro:if value="false">
    <kept/>
  </xacro:if>
  <after/>
</robot>
