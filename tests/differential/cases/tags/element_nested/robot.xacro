<?xml version="1.0"?>
<robot name="r" xmlns:xacro="http://www.ros.org/wiki/xacro">
  <xacro:element xacro:name="outer"><xacro:element xacro:name="inner"/></xacro:element>
</robot>
