<?xml version="1.0"?>
<robot name="r" xmlns:xacro="http://www.ros.org/wiki/xacro">
  <xacro:property name="width" value="0.2"/>
  <link name="base">
    <visual><geometry><box size="${width} ${wheelbase} 0.1"/></geometry></visual>
  </link>
</robot>
