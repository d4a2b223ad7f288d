<?xml version="1.0"?>
<robot name="r" xmlns:xacro="http://www.ros.org/wiki/xacro">
  <xacro:macro name="m" params="v"><called v="${v}"/></xacro:macro>
  <xacro:element xacro:name="xacro:m" v="5"/>
</robot>
