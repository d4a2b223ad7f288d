<?xml version="1.0"?>
<robot xmlns:xacro="http://www.ros.org/wiki/xacro">
<xacro:macro name="m"><xacro:property name="out" value="fromns" scope="parent"/></xacro:macro>
</robot>
