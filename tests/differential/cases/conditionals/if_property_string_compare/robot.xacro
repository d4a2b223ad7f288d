<?xml version="1.0"?>
<robot name="r" xmlns:xacro="http://www.ros.org/wiki/xacro">
  <xacro:property name="mode" value="fast"/>
  <xacro:if value="${mode == 'fast'}"><fast/></xacro:if>
  <xacro:if value="${mode == 'slow'}"><slow/></xacro:if>
</robot>
