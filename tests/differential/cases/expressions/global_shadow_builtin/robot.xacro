<?xml version="1.0"?>
<robot name="r" xmlns:xacro="http://www.ros.org/wiki/xacro">
  <xacro:property name="len" value="3"/>
  <x v="${len}" w="${python.len('ab')}"/>
</robot>
