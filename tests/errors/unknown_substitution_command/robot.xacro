<?xml version="1.0"?>
<robot name="r" xmlns:xacro="http://www.ros.org/wiki/xacro">
  <link name="base">
    <visual><geometry>
      <mesh filename="$(find_pkg my_robot)/meshes/base.dae"/>
    </geometry></visual>
  </link>
</robot>
