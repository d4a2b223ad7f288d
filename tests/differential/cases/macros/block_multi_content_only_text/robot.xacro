<?xml version="1.0"?>
<robot name="r" xmlns:xacro="http://www.ros.org/wiki/xacro">
  <xacro:macro name="m" params="**b">
    <w><xacro:insert_block name="b"/></w>
  </xacro:macro>
  <xacro:m><t>just text</t></xacro:m>
</robot>
