<?xml version="1.0"?>
<robot name="gurdy" xmlns:xacro="http://www.ros.org/wiki/xacro">
  <xacro:macro name="upper_leg" params="number *origin">
    <link name="upperleg_M${number}_link"/>
  </xacro:macro>
  <xacro:upper_leg number="1">
    <origin xyz="-0.0 0.0 0.0" rpy="0 0 0"/>
  </xacro:blue_shape>
</robot>
