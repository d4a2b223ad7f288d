<?xml version="1.0"?>
<robot name="r" xmlns:xacro="http://www.ros.org/wiki/xacro">
  <xacro:property name="${'p' + str(1)}" value="x"/>
  <a v="${p1}"/>
</robot>
