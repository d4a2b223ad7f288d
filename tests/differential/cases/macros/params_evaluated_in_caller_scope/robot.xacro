<?xml version="1.0"?>
<robot name="r" xmlns:xacro="http://www.ros.org/wiki/xacro">
  <xacro:macro name="inner" params="v">
    <x v="${v}"/>
  </xacro:macro>
  <xacro:macro name="outer" params="v">
    <xacro:inner v="${v * 2}"/>
  </xacro:macro>
  <xacro:outer v="21"/>
</robot>
