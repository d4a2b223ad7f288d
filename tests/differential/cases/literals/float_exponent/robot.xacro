<?xml version="1.0"?>
<robot name="r" xmlns:xacro="http://www.ros.org/wiki/xacro">
  <xacro:property name="p" value="1e3"/>
  <a v="${p}">${p}</a>
</robot>
