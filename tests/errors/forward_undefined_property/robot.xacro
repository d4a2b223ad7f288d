<?xml version="1.0"?>
<robot name="r" xmlns:xacro="http://www.ros.org/wiki/xacro">
  <xacro:property name="wheel_radius" value="0.1"/>
  <xacro:macro name="wheel" params="wheel_radius:=^ wheel_width:=^">
    <link name="w"><visual><geometry>
      <cylinder radius="${wheel_radius}" length="${wheel_width}"/>
    </geometry></visual></link>
  </xacro:macro>
  <xacro:wheel/>
</robot>
