<?xml version="1.0"?>
<robot xmlns:xacro="http://www.ros.org/wiki/xacro">
  <xacro:macro name="finger" params="side y">
    <link name="${side}_finger">
      <visual><geometry><box size="0.01 0.01 ${gripper.finger_length}"/></geometry></visual>
    </link>
    <joint name="${side}_finger_joint" type="prismatic">
      <parent link="palm"/>
      <child link="${side}_finger"/>
      <origin xyz="0 ${y} 0"/>
      <limit lower="0" upper="${gripper.finger_gap/2}" effort="20" velocity="0.05"/>
    </joint>
  </xacro:macro>
</robot>
