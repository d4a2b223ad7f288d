<?xml version="1.0"?>
<robot name="camera" xmlns:xacro="http://www.ros.org/wiki/xacro">
  <link name="camera_link">
    <visual><geometry><box size="${camera_size} 0.05 0.05"/></geometry></visual>
  </link>
</robot>
