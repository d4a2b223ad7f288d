<?xml version="1.0"?>
<robot name="r" xmlns:xacro="http://www.ros.org/wiki/xacro">
  <xacro:property name="base_size" value="0.5"/>
  <xacro:include filename="urdf/base.xacro"/>
</robot>
