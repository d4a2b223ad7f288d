<?xml version="1.0"?>
<robot name="r" xmlns:xacro="http://www.ros.org/wiki/xacro">
  <xacro:property name="leg_len" value="0.4"/>
  <xacro:include filename="parts/leg.xacro"/>
  <xacro:leg side="left"/>
</robot>
