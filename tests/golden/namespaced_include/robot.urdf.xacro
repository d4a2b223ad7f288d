<?xml version="1.0"?>
<robot xmlns:xacro="http://www.ros.org/wiki/xacro" name="camera_bot">
  <!-- the robot has its own "width"; the camera's is cam.width -->
  <xacro:property name="width" value="0.5"/>
  <xacro:include filename="sensors/camera.xacro" ns="cam"/>

  <link name="base_link">
    <visual><geometry><box size="${width} ${width} 0.1"/></geometry></visual>
  </link>

  <xacro:cam.camera name="front_camera" parent="base_link">
    <origin xyz="${width/2 + cam.width/2} 0 0.05" rpy="0 0 0"/>
  </xacro:cam.camera>
  <xacro:cam.camera name="rear_camera" parent="base_link">
    <origin xyz="${-(width/2 + cam.width/2)} 0 0.05" rpy="0 0 ${pi}"/>
  </xacro:cam.camera>
</robot>
