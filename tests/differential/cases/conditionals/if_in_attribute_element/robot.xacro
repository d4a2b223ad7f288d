<?xml version="1.0"?>
<robot name="r" xmlns:xacro="http://www.ros.org/wiki/xacro">
  <link name="l">
    <xacro:if value="1">
      <visual/>
    </xacro:if>
    <xacro:if value="0">
      <collision/>
    </xacro:if>
  </link>
</robot>
