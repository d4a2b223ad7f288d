<?xml version="1.0"?>
<robot name="r" xmlns:xacro="http://www.ros.org/wiki/xacro">
  <xacro:macro name="wheel" params="prefix radius:=${default_radius}">
    <link name="${prefix}_wheel"/>
  </xacro:macro>
  <xacro:wheel prefix="left"/>
</robot>
