<?xml version="1.0"?>
<robot name="r" xmlns:xacro="http://www.ros.org/wiki/xacro">
  <xacro:property name="p" value="True"/>
  <a v="${p and 1}">${p and 1}</a>
</robot>
