<?xml version="1.0"?>
<robot name="r" xmlns:xacro="http://www.ros.org/wiki/xacro">
  <xacro:macro name="m" params="tag"><xacro:element xacro:name="${tag}" from="macro"/></xacro:macro>
  <xacro:m tag="visual"/>
  <xacro:m tag="collision"/>
</robot>
