<?xml version="1.0"?>
<robot name="r" xmlns:xacro="http://www.ros.org/wiki/xacro">
  <link name="l">
    <visual>
      <xacro:include filename="inc.xacro"/>
    </visual>
  </link>
</robot>
