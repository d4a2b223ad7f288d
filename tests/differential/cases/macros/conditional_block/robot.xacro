<?xml version="1.0"?>
<robot name="r" xmlns:xacro="http://www.ros.org/wiki/xacro">
  <xacro:macro name="m" params="*b"><w><xacro:insert_block name="b"/></w></xacro:macro>
  <xacro:m>
    <xacro:if value="0"><first/></xacro:if>
    <xacro:unless value="0"><second/></xacro:unless>
  </xacro:m>
</robot>
