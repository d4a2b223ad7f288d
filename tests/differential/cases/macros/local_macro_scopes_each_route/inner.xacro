<?xml version="1.0"?>
<robot xmlns:xacro="http://www.ros.org/wiki/xacro">
  <xacro:macro name="inner"><link name="by_include"/></xacro:macro>
</robot>
