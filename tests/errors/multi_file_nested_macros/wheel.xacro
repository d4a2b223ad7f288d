<?xml version="1.0"?>
<robot name="wheel" xmlns:xacro="http://www.ros.org/wiki/xacro">
  <xacro:macro name="wheel" params="side radius">
    <link name="${side}_wheel">
      <inertial><mass value="${radius / 0}"/></inertial>
    </link>
  </xacro:macro>
</robot>
