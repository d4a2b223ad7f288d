<?xml version="1.0"?>
<robot name="r" xmlns:xacro="http://www.ros.org/wiki/xacro">
  <xacro:macro name="m" params="flag">
    <xacro:if value="${flag}"><yes/></xacro:if>
    <xacro:unless value="${flag}"><no/></xacro:unless>
  </xacro:macro>
  <xacro:m flag="true"/>
  <xacro:m flag="0"/>
</robot>
