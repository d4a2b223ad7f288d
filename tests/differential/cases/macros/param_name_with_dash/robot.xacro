<?xml version="1.0"?>
<robot name="r" xmlns:xacro="http://www.ros.org/wiki/xacro">
  <xacro:macro name="m" params="my-p">
    <x/>
  </xacro:macro>
  <xacro:m my-p="1"/>
</robot>
