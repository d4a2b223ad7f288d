<?xml version="1.0"?>
<robot name="r" xmlns:xacro="http://www.ros.org/wiki/xacro">
  <xacro:property name="a" value="2"/>
  <xacro:property name="b" value="0.5"/>
  <x v="${a * b}" w="${a ** 3 / b}"/>
</robot>
