<?xml version="1.0"?>
<robot name="r" xmlns:xacro="http://www.ros.org/wiki/xacro">
  <xacro:macro name="m">
    <xacro:property name="loc" value="1"/>
    <a v="${loc}"/>
  </xacro:macro>
  <xacro:m/>
  <xacro:property name="loc" default="outside"/>
  <b v="${loc}"/>
</robot>
