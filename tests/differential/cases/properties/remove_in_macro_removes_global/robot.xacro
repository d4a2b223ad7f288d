<?xml version="1.0"?>
<robot name="r" xmlns:xacro="http://www.ros.org/wiki/xacro">
  <xacro:property name="p" value="1"/>
  <xacro:macro name="m">
    <xacro:property name="p" remove="true"/>
  </xacro:macro>
  <xacro:m/>
  <xacro:property name="p" default="gone"/>
  <a v="${p}"/>
</robot>
