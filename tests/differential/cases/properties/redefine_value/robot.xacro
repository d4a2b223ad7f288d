<?xml version="1.0"?>
<robot name="r" xmlns:xacro="http://www.ros.org/wiki/xacro">
  <xacro:property name="p" value="1"/>
  <a v="${p}"/>
  <xacro:property name="p" value="2"/>
  <b v="${p}"/>
</robot>
