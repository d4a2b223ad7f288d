<?xml version="1.0"?>
<robot name="r" xmlns:xacro="http://www.ros.org/wiki/xacro">
  <xacro:property name="b">some text ${1+1}</xacro:property>
  <x><xacro:insert_block name="b"/></x>
</robot>
