<?xml version="1.0"?>
<robot name="leg" xmlns:xacro="http://www.ros.org/wiki/xacro">
  <xacro:macro name="leg" params="side">
    <link name="${side}_leg">
      <inertial>
        <mass value="${leg_mass}"/>
      </inertial>
    </link>
  </xacro:macro>
</robot>
