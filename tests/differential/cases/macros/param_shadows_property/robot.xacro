<?xml version="1.0"?>
<robot name="r" xmlns:xacro="http://www.ros.org/wiki/xacro">
  <xacro:property name="v" value="global"/>
  <xacro:macro name="m" params="v">
    <x v="${v}"/>
  </xacro:macro>
  <xacro:m v="param"/>
  <y v="${v}"/>
</robot>
