<?xml version="1.0"?>
<robot name="r" xmlns:xacro="http://www.ros.org/wiki/xacro">
  <xacro:property name="tag" value=""/>
  <xacro:element xacro:name="${tag}"/>
</robot>
