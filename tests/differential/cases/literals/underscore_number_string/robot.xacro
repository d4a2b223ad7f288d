<?xml version="1.0"?>
<robot name="r" xmlns:xacro="http://www.ros.org/wiki/xacro">
  <xacro:property name="p" value="1_000"/>
  <a v="${p + 'x'}">${p + 'x'}</a>
</robot>
