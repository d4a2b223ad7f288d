<?xml version="1.0"?>
<robot name="r" xmlns:xacro="http://www.ros.org/wiki/xacro">
  <xacro:property name="_x" value="1"/>
  <xacro:property name="größe" value="2"/>
  <a v="${_x}${größe}"/>
</robot>
