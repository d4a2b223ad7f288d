<?xml version="1.0"?>
<robot name="r" xmlns:xacro="http://www.ros.org/wiki/xacro">
  <xacro:if value="1"><xacro:element xacro:name="yes"/></xacro:if>
</robot>
