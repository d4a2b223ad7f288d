<?xml version="1.0"?>
<robot name="r" xmlns:xacro="http://www.ros.org/wiki/xacro">
  <xacro:property name="use" value="true"/>
  <xacro:if value="${use}"><a/></xacro:if>
  <xacro:unless value="${use}"><b/></xacro:unless>
</robot>
