<?xml version="1.0"?>
<robot name="r" xmlns:xacro="http://www.ros.org/wiki/xacro">
  <xacro:macro name="m">only text</xacro:macro>
  <a><xacro:m/></a>
</robot>
