<?xml version="1.0"?>
<robot name="r" xmlns:xacro="http://www.ros.org/wiki/xacro">
  <xacro:macro name="inner">
    <x v="${secret}"/>
  </xacro:macro>
  <xacro:macro name="outer" params="secret">
    <xacro:inner/>
  </xacro:macro>
  <xacro:outer secret="42"/>
</robot>
