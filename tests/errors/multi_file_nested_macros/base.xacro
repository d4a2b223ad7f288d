<?xml version="1.0"?>
<robot name="base" xmlns:xacro="http://www.ros.org/wiki/xacro">
  <xacro:include filename="wheel.xacro"/>
  <xacro:macro name="base">
    <xacro:wheel side="left" radius="0.1"/>
  </xacro:macro>
</robot>
