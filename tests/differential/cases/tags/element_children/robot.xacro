<?xml version="1.0"?>
<robot name="r" xmlns:xacro="http://www.ros.org/wiki/xacro">
  <xacro:element xacro:name="joint" name="${1+1}" type="fixed">
    <parent link="a"/>
    <child link="b"/>
  </xacro:element>
</robot>
