<?xml version="1.0"?>
<robot name="r" xmlns:xacro="http://www.ros.org/wiki/xacro">
  <xacro:property name="g" value="1" scope="global"/>
  <x v="${g}"/>
</robot>
