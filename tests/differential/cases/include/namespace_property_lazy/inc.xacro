<?xml version="1.0"?>
<robot xmlns:xacro="http://www.ros.org/wiki/xacro">
<xacro:property name="a" value="2"/>
<xacro:property name="b" value="${a * 3}"/>
</robot>
