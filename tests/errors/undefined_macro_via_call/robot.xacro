<?xml version="1.0"?>
<robot name="r" xmlns:xacro="http://www.ros.org/wiki/xacro">
  <xacro:macro name="caster"><link name="caster"/></xacro:macro>
  <xacro:call macro="castor"/>
</robot>
