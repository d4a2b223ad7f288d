<?xml version="1.0"?>
<robot name="r" xmlns:xacro="http://www.ros.org/wiki/xacro">
  <xacro:property name="base_mass" value="2"/>
  <link name="l"><inertial>
    <mass value="${base_mass +
                  payload_mass}"/>
  </inertial></link>
</robot>
