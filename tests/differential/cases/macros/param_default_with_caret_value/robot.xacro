<?xml version="1.0"?>
<robot name="r" xmlns:xacro="http://www.ros.org/wiki/xacro">
  <xacro:property name="a" value="c"/>
  <xacro:macro name="m" params="a:=^|d">
    <x a="${a}"/>
  </xacro:macro>
  <xacro:m a="explicit"/>
</robot>
