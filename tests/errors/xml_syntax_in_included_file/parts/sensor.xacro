<?xml version="1.0"?>
<robot name="sensor" xmlns:xacro="http://www.ros.org/wiki/xacro">
  <link name="camera">
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/
    </visual>
  </link>
</robot>
