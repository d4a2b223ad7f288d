<?xml version="1.0"?>
<robot name="r" xmlns:xacro="http://www.ros.org/wiki/xacro">
  <xacro:property name="math" value="no"/>
  <a v="${math}" w="${sin(0)}"/>
</robot>
