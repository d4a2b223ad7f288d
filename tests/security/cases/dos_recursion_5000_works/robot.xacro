<?xml version="1.0"?>
<robot xmlns:xacro="http://www.ros.org/wiki/xacro" name="r">
  <xacro:macro name="r" params="n"><xacro:if value="${n > 0}"><xacro:r n="${n-1}"/></xacro:if></xacro:macro>
  <xacro:r n="5000"/>
  <done/>
</robot>
