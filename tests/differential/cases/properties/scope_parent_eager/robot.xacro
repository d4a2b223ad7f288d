<?xml version="1.0"?>
<robot name="r" xmlns:xacro="http://www.ros.org/wiki/xacro">
  <xacro:macro name="m" params="p">
    <xacro:property name="out" value="${p}" scope="parent"/>
  </xacro:macro>
  <xacro:m p="7"/>
  <x v="${out}"/>
</robot>
