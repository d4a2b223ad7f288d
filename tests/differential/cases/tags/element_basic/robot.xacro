<?xml version="1.0"?>
<robot name="r" xmlns:xacro="http://www.ros.org/wiki/xacro">
  <xacro:property name="t" value="link"/>
  <xacro:element xacro:name="${t}" name="l1"/>
</robot>
