<?xml version="1.0"?>
<robot name="r" xmlns:xacro="http://www.ros.org/wiki/xacro">
  <xacro:arg name="a" default="A"/>
  <xacro:property name="p" value="2"/>
  <a v="x ${p} y $(arg a) z ${p*2}"/>
</robot>
