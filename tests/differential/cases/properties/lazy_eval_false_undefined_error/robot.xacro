<?xml version="1.0"?>
<robot name="r" xmlns:xacro="http://www.ros.org/wiki/xacro">
  <xacro:property name="a" value="${b}" lazy_eval="false"/>
  <xacro:property name="b" value="2"/>
  <x v="${a}"/>
</robot>
