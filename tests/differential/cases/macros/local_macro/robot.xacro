<?xml version="1.0"?>
<robot name="r" xmlns:xacro="http://www.ros.org/wiki/xacro">
  <xacro:macro name="outer">
    <xacro:macro name="inner" params="v">
      <i v="${v}"/>
    </xacro:macro>
    <xacro:inner v="1"/>
    <xacro:inner v="2"/>
  </xacro:macro>
  <xacro:outer/>
</robot>
