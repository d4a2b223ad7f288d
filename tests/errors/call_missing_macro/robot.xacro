<?xml version="1.0"?>
<robot name="r" xmlns:xacro="http://www.ros.org/wiki/xacro">
  <xacro:macro name="m"><link name="l"/></xacro:macro>
  <xacro:call name="m"/>
</robot>
