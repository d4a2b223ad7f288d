<?xml version="1.0"?>
<robot name="r" xmlns:xacro="http://www.ros.org/wiki/xacro">
  <xacro:macro name="inner" params="*b">
    <in><xacro:insert_block name="b"/></in>
  </xacro:macro>
  <xacro:macro name="outer" params="*b">
    <xacro:inner>
      <xacro:insert_block name="b"/>
    </xacro:inner>
  </xacro:macro>
  <xacro:outer><payload/></xacro:outer>
</robot>
