<?xml version="1.0"?>
<robot name="r" xmlns:xacro="http://www.ros.org/wiki/xacro">
  <xacro:property name="limits" value="${xacro.load_yaml('config/joint_limits.yaml')}"/>
  <joint name="j" type="revolute">
    <limit effort="${limits['effort']}" velocity="1" lower="0" upper="1"/>
  </joint>
</robot>
