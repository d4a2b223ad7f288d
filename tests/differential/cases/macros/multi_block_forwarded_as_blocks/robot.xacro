<?xml version="1.0"?>
<robot name="r" xmlns:xacro="http://www.ros.org/wiki/xacro">
  <xacro:macro name="two" params="*a *b"><pair><xacro:insert_block name="b"/><xacro:insert_block name="a"/></pair></xacro:macro>
  <xacro:macro name="fwd" params="**c"><xacro:two><xacro:insert_block name="c"/></xacro:two></xacro:macro>
  <xacro:fwd><holder><x/><y/></holder></xacro:fwd>
</robot>
