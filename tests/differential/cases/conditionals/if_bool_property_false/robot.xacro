<?xml version="1.0"?>
<robot name="r" xmlns:xacro="http://www.ros.org/wiki/xacro">
  <xacro:property name="f" value="False"/>
  <xacro:if value="${f}"><no/></xacro:if>
  <xacro:if value="${not f}"><yes/></xacro:if>
</robot>
