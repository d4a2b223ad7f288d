<?xml version="1.0"?>
<robot name="r" xmlns:xacro="http://www.ros.org/wiki/xacro">
  <xacro:macro name="call" params="x">
    <link name="${x}"/>
  </xacro:macro>
</robot>
