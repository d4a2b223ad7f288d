<?xml version="1.0"?>
<robot name="r" xmlns:xacro="http://www.ros.org/wiki/xacro">
  <xacro:property name="p" value="${[1, 2.5, 'a']}"/>
  <a v="${p[2]}${p}">${p[2]}${p}</a>
</robot>
