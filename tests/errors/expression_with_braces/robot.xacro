<?xml version="1.0"?>
<robot name="r" xmlns:xacro="http://www.ros.org/wiki/xacro">
  <xacro:property name="colors" value="${ {'red': '1 0 0 1'} }"/>
  <material name="m"><color rgba="${colors['red']}"/></material>
</robot>
