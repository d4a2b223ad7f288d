<?xml version="1.0"?>
<robot name="r" xmlns:xacro="http://www.ros.org/wiki/xacro">
  <link name="base"><!-- ok -->
    <visual><material name="dark&nbsp;grey"/></visual>
  </link>
</robot>
