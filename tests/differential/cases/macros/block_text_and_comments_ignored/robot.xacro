<?xml version="1.0"?>
<robot name="r" xmlns:xacro="http://www.ros.org/wiki/xacro">
  <xacro:macro name="m" params="*a">
    <xacro:insert_block name="a"/>
  </xacro:macro>
  <xacro:m>
    some text
    <!-- a comment -->
    <blk/>
  </xacro:m>
</robot>
