<?xml version="1.0"?>
<robot name="r" xmlns:xacro="http://www.ros.org/wiki/xacro">
  <link name="l"><visual><geometry>
    <box size="${[0.1, 0.2][0, 1]} 1 1"/>
  </geometry></visual></link>
</robot>
