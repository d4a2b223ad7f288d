<?xml version="1.0"?>
<robot name="r" xmlns:xacro="http://www.ros.org/wiki/xacro">
  <xacro:macro name="m" xmlns:foo="http://example.com/foo">
    <foo:x/>
  </xacro:macro>
  <link name="l">
    <xacro:m/>
  </link>
</robot>
