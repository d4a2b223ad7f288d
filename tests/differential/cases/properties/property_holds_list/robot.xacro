<?xml version="1.0"?>
<robot name="r" xmlns:xacro="http://www.ros.org/wiki/xacro">
  <xacro:property name="l" value="${[1, 2, 3]}"/>
  <x v="${l[1]}" w="${len(l)}"/>
</robot>
