<?xml version="1.0"?>
<robot name="r" xmlns:xacro="http://www.ros.org/wiki/xacro">
  <xacro:macro name="m" params="*b">
    <xacro:insert_block block="b"/>
  </xacro:macro>
  <xacro:m><link name="l"/></xacro:m>
</robot>
