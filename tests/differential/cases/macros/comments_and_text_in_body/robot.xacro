<?xml version="1.0"?>
<robot name="r" xmlns:xacro="http://www.ros.org/wiki/xacro">
  <xacro:macro name="m">
    <!-- in body -->
    some text
    <x/>
  </xacro:macro>
  <link name="l">
    <xacro:m/>
  </link>
</robot>
