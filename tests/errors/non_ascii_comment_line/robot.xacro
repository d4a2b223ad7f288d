<?xml version="1.0"?>
<robot name="r" xmlns:xacro="http://www.ros.org/wiki/xacro">
  <xacro:property name="groesse" value="0.3"/>
  <link name="l"><visual><geometry><!-- Größe in m --><box size="${größe} 1 1"/></geometry></visual></link>
</robot>
