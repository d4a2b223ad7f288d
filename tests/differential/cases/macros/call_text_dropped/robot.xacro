<?xml version="1.0"?>
<robot name="r" xmlns:xacro="http://www.ros.org/wiki/xacro">
  <xacro:macro name="m">
    <x/>
  </xacro:macro>
  <xacro:m>dropped text ${1+1}</xacro:m>
</robot>
