<?xml version="1.0"?>
<robot name="r" xmlns:xacro="http://www.ros.org/wiki/xacro">
  <xacro:property name="x" value="1"/>
  <joint name="j" type="fixed">
    <origin xyz="${x} ${x 2} 0"/>
  </joint>
</robot>
