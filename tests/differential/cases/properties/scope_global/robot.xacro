<?xml version="1.0"?>
<robot name="r" xmlns:xacro="http://www.ros.org/wiki/xacro">
  <xacro:macro name="inner">
    <xacro:property name="g" value="deep" scope="global"/>
  </xacro:macro>
  <xacro:macro name="outer"><xacro:inner/></xacro:macro>
  <xacro:outer/>
  <x v="${g}"/>
</robot>
