<?xml version="1.0"?>
<robot name="r" xmlns:xacro="http://www.ros.org/wiki/xacro">
  <a>x<xacro:property name="p" value="1"/><xacro:property name="q" value="2"/></a>
  <b>y<xacro:property name="r" value="1"/><c/></b>
</robot>
