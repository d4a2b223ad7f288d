<?xml version="1.0"?>
<robot name="r" xmlns:xacro="http://www.ros.org/wiki/xacro">
  <xacro:macro name="m">MID</xacro:macro>
  <a>left <xacro:m/> right</a>
</robot>
