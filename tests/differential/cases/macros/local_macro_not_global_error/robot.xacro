<?xml version="1.0"?>
<robot name="r" xmlns:xacro="http://www.ros.org/wiki/xacro">
  <xacro:macro name="outer">
    <xacro:macro name="inner"><i/></xacro:macro>
  </xacro:macro>
  <xacro:outer/>
  <xacro:inner/>
</robot>
