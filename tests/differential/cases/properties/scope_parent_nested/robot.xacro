<?xml version="1.0"?>
<robot name="r" xmlns:xacro="http://www.ros.org/wiki/xacro">
  <xacro:macro name="inner">
    <xacro:property name="v" value="inner" scope="parent"/>
  </xacro:macro>
  <xacro:macro name="outer">
    <xacro:inner/>
    <a v="${v}"/>
  </xacro:macro>
  <xacro:property name="v" value="global"/>
  <xacro:outer/>
  <b v="${v}"/>
</robot>
