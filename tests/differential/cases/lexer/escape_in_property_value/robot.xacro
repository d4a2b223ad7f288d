<?xml version="1.0"?>
<robot name="r" xmlns:xacro="http://www.ros.org/wiki/xacro">
  <xacro:property name="x" value="9"/>
  <xacro:property name="p" value="$${x}"/>
  <a v="${p}"/>
</robot>
