<?xml version="1.0"?>
<robot name="base" xmlns:xacro="http://www.ros.org/wiki/xacro">
  <link name="base">
    <visual><geometry><box size="${base_sise} ${base_size} 0.1"/></geometry></visual>
  </link>
</robot>
