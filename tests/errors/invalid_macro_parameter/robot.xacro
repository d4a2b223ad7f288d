<?xml version="1.0"?>
<robot name="r" xmlns:xacro="http://www.ros.org/wiki/xacro">
  <xacro:macro name="leg" params="prefix length:=0.3 mass">
    <link name="${prefix}_leg"/>
  </xacro:macro>
  <xacro:leg prefix="front" lenght="0.5" mass="1"/>
</robot>
