<?xml version="1.0"?>
<robot name="r" xmlns:xacro="http://www.ros.org/wiki/xacro">
  <xacro:arg name="n" default="3"/>
  <xacro:if value="$(eval n &gt; 2)"><big/></xacro:if>
</robot>
