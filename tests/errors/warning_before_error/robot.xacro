<?xml version="1.0"?>
<robot name="r" xmlns:xacro="http://www.ros.org/wiki/xacro">
  <xacro:property name="width" valeu="0.2"/>
  <link name="l"><visual><geometry><box size="${width} 1 1"/></geometry></visual></link>
</robot>
