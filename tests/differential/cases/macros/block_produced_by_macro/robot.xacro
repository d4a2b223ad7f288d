<?xml version="1.0"?>
<robot name="r" xmlns:xacro="http://www.ros.org/wiki/xacro">
  <xacro:macro name="mk" params="n"><made n="${n}"/></xacro:macro>
  <xacro:macro name="m" params="*b">
    <w><xacro:insert_block name="b"/></w>
  </xacro:macro>
  <xacro:m><xacro:mk n="1"/></xacro:m>
</robot>
