<?xml version="1.0"?>
<robot name="r" xmlns:xacro="http://www.ros.org/wiki/xacro">
  <xacro:property name="bad" value="${1/0}"/>
  <x v="ok"/>
</robot>
