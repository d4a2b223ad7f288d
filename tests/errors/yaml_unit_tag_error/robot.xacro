<?xml version="1.0"?>
<robot name="r" xmlns:xacro="http://www.ros.org/wiki/xacro">
  <xacro:property name="limits" value="${xacro.load_yaml('limits.yaml')}"/>
  <joint name="j" type="revolute">
    <limit lower="${limits['lower']}" upper="${limits['upper']}" effort="1" velocity="1"/>
  </joint>
</robot>
