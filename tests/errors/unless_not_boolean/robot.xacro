<?xml version="1.0"?>
<robot name="r" xmlns:xacro="http://www.ros.org/wiki/xacro">
  <xacro:property name="camera" value="off"/>
  <xacro:unless value="${camera}">
    <link name="none"/>
  </xacro:unless>
</robot>
