<?xml version="1.0"?>
<robot name="r" xmlns:xacro="http://www.ros.org/wiki/xacro">
  <xacro:property name="part" value="arm"/>
  <xacro:include filename="${part}.xacro"/>
</robot>
