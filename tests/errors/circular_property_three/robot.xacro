<?xml version="1.0"?>
<robot name="r" xmlns:xacro="http://www.ros.org/wiki/xacro">
  <xacro:property name="length" value="${width * 2}"/>
  <xacro:property name="width" value="${height + 0.1}"/>
  <xacro:property name="height" value="${length / 3}"/>
  <link name="l"><visual><geometry><box size="${length} 1 1"/></geometry></visual></link>
</robot>
