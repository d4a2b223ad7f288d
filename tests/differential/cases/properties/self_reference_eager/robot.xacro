<?xml version="1.0"?>
<robot name="r" xmlns:xacro="http://www.ros.org/wiki/xacro">
  <xacro:property name="a" value="1"/>
  <xacro:property name="a" value="${a + 1}" lazy_eval="false"/>
  <x v="${a}"/>
</robot>
