<?xml version="1.0"?>
<robot name="r" xmlns:xacro="http://www.ros.org/wiki/xacro">
  <xacro:macro name="joint_between" params="parent child xyz rpy:='0 0 0'">
    <joint name="${parent}_${child}" type="fixed"/>
  </xacro:macro>
  <xacro:joint_between parent="base"/>
</robot>
