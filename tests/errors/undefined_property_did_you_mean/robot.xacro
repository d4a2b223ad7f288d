<?xml version="1.0"?>
<robot name="r" xmlns:xacro="http://www.ros.org/wiki/xacro">
  <xacro:property name="leg_len" value="0.4"/>
  <link name="leg">
    <inertial>
      <mass value="${leg_lenght * 2}"/>
    </inertial>
  </link>
</robot>
