<?xml version="1.0"?>
<!-- Colours of the Gurdy robot. Included by gurdy.urdf.xacro; the materials are
     defined once at robot level and referenced by name from the visuals. -->
<robot xmlns:xacro="http://www.ros.org/wiki/xacro">

  <material name="blue">
    <color rgba="0 0 0.8 1"/>
  </material>

  <material name="red">
    <color rgba="0.8 0 0 1"/>
  </material>

  <material name="green">
    <color rgba="0 0.8 0 1"/>
  </material>

</robot>
