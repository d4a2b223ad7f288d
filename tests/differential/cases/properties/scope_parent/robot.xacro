<?xml version="1.0"?>
<robot name="r" xmlns:xacro="http://www.ros.org/wiki/xacro">
  <xacro:macro name="m">
    <xacro:property name="out" value="${2 * 21}" scope="parent"/>
  </xacro:macro>
  <xacro:m/>
  <x v="${out}"/>
</robot>
