<?xml version="1.0"?>
<robot name="r" xmlns:xacro="http://www.ros.org/wiki/xacro">
  <xacro:macro name="m">
    <xacro:property name="q" value="1" scope="weird"/>
    <a v="${q}"/>
  </xacro:macro>
  <xacro:m/>
  <xacro:property name="q" default="none"/>
  <b v="${q}"/>
</robot>
